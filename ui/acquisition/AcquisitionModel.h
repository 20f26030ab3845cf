#pragma once
// The program's side of a suit session (io/SuitSession.h): which suits there are (and the software suit,
// offered and labelled as such when none is plugged in), connecting, calibrating, recording, and the live
// pose. A 60 Hz timer takes the session's newest pose (never one signal per report): the document shows it
// as live content (one frame, Document::setLiveFrame, so the 3D view, the table and the editor follow) and
// its clinical angles go to the live traces. Stopping a recording ends the session and asks for the
// recording to be opened for review (recordingFinished).

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include "core/ClinicalAngles.h"
#include "core/SegmentFrames.h"
#include "core/SuitBody.h"
#include "io/SuitSession.h"
#include "io/SuitTransport.h"

namespace kinema::ui {

class Document;

/// One entry of the device list.
struct SuitChoice {
    QString label;    ///< what the list shows
    QString tooltip;
    io::suit::SuitDeviceInfo info;
};

class AcquisitionModel : public QObject {
    Q_OBJECT
public:
    explicit AcquisitionModel(Document* document, QObject* parent = nullptr);
    ~AcquisitionModel() override;

    /// Asked before the live view replaces the open document (true: go on). Default: always.
    void setConfirmReplace(std::function<bool()> confirm) { m_confirmReplace = std::move(confirm); }
    /// The software suit plays the emulator as fast as it is read instead of in real time (tests only).
    void setEmulatorRealTime(bool realTime) { m_emulatorRealTime = realTime; }

    /// Enumerates the suits on USB again; the software suit is always the last entry.
    void refreshDevices();
    const std::vector<SuitChoice>& devices() const { return m_devices; }
    /// What enumeration said when it failed (empty when it worked).
    QString enumerationError() const { return m_enumerationError; }

    /// Connects to devices()[index]; false (and message()) when it cannot start.
    bool connectDevice(int index, double heightCm);
    void disconnectDevice();
    bool isConnected() const { return m_session != nullptr; }

    void calibrate(core::suit::CalibrationPose pose, double countdownSeconds, double seconds);
    void resetHeading();
    /// Starts recording to `bvhPath` (a calibration must exist or be under way).
    bool startRecording(const QString& bvhPath);
    void stopRecording();
    bool isRecording() const;
    QString recordingPath() const { return m_recordingPath; }

    /// The session's state as last polled.
    const io::suit::SessionStatus& status() const { return m_status; }
    const io::suit::AcquisitionCounters& counters() const { return m_counters; }
    const io::suit::LatestPose& latestPose() const { return m_latest; }
    /// The suit's newest status report (battery, link, sensors present), when one arrived.
    const std::optional<core::suit::StatusReport>& deviceStatus() const { return m_deviceStatus; }
    double latencyP99Ms() const { return m_latencyP99Ms; }
    /// Seconds recorded (device frames × frame time).
    double recordedSeconds() const;
    double frameTimeSeconds() const;
    QString deviceLabel() const { return m_deviceLabel; }
    /// The newest clinical angles of the live pose (kAngleColumnCount; NaN where none).
    const std::vector<double>& liveAngles() const { return m_angles; }
    QString message() const { return m_message; }

    /// Takes the newest pose now (the timer does it 60 times a second).
    void poll();

signals:
    void devicesChanged();
    void connectionChanged(bool connected);
    /// The status, counters or message changed (at most ten times a second).
    void statusChanged();
    /// A new live pose: device time in seconds and the clinical angles.
    void livePose(double timeSeconds, const std::vector<double>& angles);
    /// A recording was finished and written: open it for review.
    void recordingFinished(const QString& bvhPath);

private:
    void say(const QString& message);
    void installLiveContent();

    Document* m_document;
    std::function<bool()> m_confirmReplace;
    bool m_emulatorRealTime = true;
    std::vector<SuitChoice> m_devices;
    QString m_enumerationError;
    std::unique_ptr<io::suit::SuitSession> m_session;
    QString m_deviceLabel;
    core::SegmentCalibration m_calibration;
    QTimer m_timer;
    QElapsedTimer m_sinceStatus;
    io::suit::SessionStatus m_status;
    io::suit::AcquisitionCounters m_counters;
    io::suit::LatestPose m_latest;
    std::optional<core::suit::StatusReport> m_deviceStatus;
    std::uint64_t m_shownSequence = ~std::uint64_t{0};
    std::uint64_t m_firstRecordedSequence = 0;
    std::uint64_t m_finishedSeen = 0;
    double m_latencyP99Ms = 0.0;
    std::vector<double> m_angles;
    QString m_recordingPath;
    QString m_message;
};

}  // namespace kinema::ui
