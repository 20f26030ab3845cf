#include "ui/acquisition/AcquisitionModel.h"

#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/SuitEmulator.h"
#include "io/SuitDemoTrack.h"
#include "ui/document/Document.h"

namespace kinema::ui {
namespace {

constexpr int kPollMs = 16;           // 60 Hz: the live figure and traces
constexpr int kStatusEveryMs = 100;   // labels and counters at most ten times a second
// The software suit stands still this long: a 3 s countdown, 3 s of calibration and a margin.
constexpr double kEmulatorStandingSeconds = 8.0;

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

AcquisitionModel::AcquisitionModel(Document* document, QObject* parent)
    : QObject(parent), m_document(document), m_angles(core::kAngleColumnCount, std::numeric_limits<double>::quiet_NaN()) {
    m_timer.setInterval(kPollMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &AcquisitionModel::poll);
    refreshDevices();
}

AcquisitionModel::~AcquisitionModel() {
    m_timer.stop();
    if (m_session) m_session->stop();
}

void AcquisitionModel::refreshDevices() {
    m_devices.clear();
    std::string error;
    for (const io::suit::SuitDeviceInfo& d : io::suit::enumerateHidSuits(&error)) {
        SuitChoice c;
        c.info = d;
        c.label = tr("%1 (serial %2)").arg(d.product.empty() ? tr("Suit") : fromStd(d.product), fromStd(d.serial));
        c.tooltip = tr("A suit on USB: %1, %2 %3").arg(fromStd(d.path), fromStd(d.manufacturer), fromStd(d.product));
        m_devices.push_back(std::move(c));
    }
    m_enumerationError = fromStd(error);
    SuitChoice emulator;
    emulator.info.kind = io::suit::SuitDeviceInfo::Kind::Emulator;
    emulator.info.path = "emulator";
    emulator.info.serial = core::suit::EmulatorOptions{}.serial;
    emulator.label = m_devices.empty() ? tr("Software suit (emulator): no suit is plugged in")
                                       : tr("Software suit (emulator)");
    emulator.tooltip = tr("Not a real suit: Kinema's software suit plays the normal demo gait through the same "
                          "protocol, for trying the acquisition without hardware. Its patient stands still for "
                          "8 s (time to calibrate), then walks four gait cycles and starts over.");
    m_devices.push_back(std::move(emulator));
    emit devicesChanged();
}

bool AcquisitionModel::connectDevice(int index, double heightCm) {
    if (m_session || index < 0 || index >= static_cast<int>(m_devices.size())) return false;
    if (m_confirmReplace && m_document->hasContent() && !m_document->isLive() && !m_confirmReplace()) return false;
    const io::suit::SuitDeviceInfo info = m_devices[static_cast<std::size_t>(index)].info;
    io::suit::SessionOptions options;
    options.heightCm = heightCm;
    io::suit::SuitAcquisition::Opener opener;
    try {
        if (info.kind == io::suit::SuitDeviceInfo::Kind::Emulator) {
            options.deviceKind = "emulator";
            // The software suit's patient stands still long enough for the panel's default countdown and
            // calibration, then walks the normal demo; the track loops (standing again, then walking).
            core::suit::MountingOptions mounting;
            mounting.calibrationSeconds = kEmulatorStandingSeconds;
            core::suit::SensorTrack track = io::suit::demoSensorTrack(mounting);
            const bool realTime = m_emulatorRealTime;
            opener = [track = std::move(track), realTime]() {
                return io::suit::openEmulatedSuit(core::suit::SuitEmulator(track, core::suit::EmulatorOptions{}), realTime);
            };
        } else {
            options.deviceKind = "hid";
            const std::string serial = info.serial.empty() ? info.path : info.serial;
            opener = [serial]() { return io::suit::openHidSuit(serial); };
        }
        options.acquisition.rateHz = 120;
        m_session = std::make_unique<io::suit::SuitSession>(std::move(opener), options);
    } catch (const std::exception& e) {
        say(tr("Could not connect to %1: %2").arg(m_devices[static_cast<std::size_t>(index)].label, fromStd(e.what())));
        m_session.reset();
        return false;
    }
    m_deviceLabel = m_devices[static_cast<std::size_t>(index)].label;
    m_calibration = core::suit::suitSegmentCalibration(m_session->skeleton());
    m_shownSequence = ~std::uint64_t{0};
    m_finishedSeen = 0;
    m_status = {};
    m_counters = {};
    m_latest = {};
    m_deviceStatus.reset();
    installLiveContent();
    m_session->start();
    m_timer.start();
    m_sinceStatus.start();
    say(tr("Connecting to %1…").arg(m_deviceLabel));
    emit connectionChanged(true);
    return true;
}

void AcquisitionModel::installLiveContent() {
    const core::Skeleton& skeleton = m_session->skeleton();
    auto content = std::make_unique<DocumentContent>();
    content->bvh.skeleton = skeleton;
    content->bvh.motion = core::Motion(1, skeleton.channelCount(), m_session->frameTimeSeconds());
    const std::vector<double> rest = core::suit::calibrationPoseRow(skeleton, core::suit::CalibrationPose::NPose);
    std::copy(rest.begin(), rest.end(), content->bvh.motion.frame(0));
    content->bvh.declaredFrames = 1;
    *content->effective = content->bvh.motion;
    *content->poses = core::PoseCache(skeleton, content->bvh.motion);
    content->displayName = tr("Live: %1").arg(m_deviceLabel);
    content->isLive = true;
    m_document->setContent(std::move(content));
}

void AcquisitionModel::disconnectDevice() {
    if (!m_session) return;
    m_timer.stop();
    m_session->stop();
    m_status = m_session->status();
    m_counters = m_session->counters();
    m_session.reset();
    m_recordingPath.clear();
    say(tr("Disconnected from %1.").arg(m_deviceLabel));
    emit connectionChanged(false);
}

void AcquisitionModel::calibrate(core::suit::CalibrationPose pose, double countdownSeconds, double seconds) {
    if (!m_session) return;
    io::suit::CalibrationRequest request;
    request.pose = pose;
    request.countdownSeconds = countdownSeconds;
    request.seconds = seconds;
    m_session->calibrate(request);
}

void AcquisitionModel::resetHeading() {
    if (m_session) m_session->resetHeading();
}

bool AcquisitionModel::startRecording(const QString& bvhPath) {
    if (!m_session || bvhPath.isEmpty() || isRecording()) return false;
    io::suit::RecordingRequest request;
    request.bvhPath = bvhPath.toStdString();
    m_recordingPath = bvhPath;
    m_firstRecordedSequence = m_latest.valid ? m_latest.sequence : 0;
    m_session->startRecording(request);
    return true;
}

void AcquisitionModel::stopRecording() {
    if (m_session) m_session->stopRecording();
}

bool AcquisitionModel::isRecording() const { return m_session && m_status.recording; }

double AcquisitionModel::frameTimeSeconds() const {
    return m_session ? m_session->frameTimeSeconds() : 1.0 / 120.0;
}

double AcquisitionModel::recordedSeconds() const {
    return static_cast<double>(m_status.recordedFrames) * frameTimeSeconds();
}

void AcquisitionModel::say(const QString& message) {
    m_message = message;
    emit statusChanged();
}

void AcquisitionModel::poll() {
    if (!m_session) return;
    m_latest = m_session->latestPose();
    if (m_latest.valid && m_latest.sequence != m_shownSequence && m_document->isLive()) {
        m_shownSequence = m_latest.sequence;
        // The live figure walks on the spot (as on a treadmill), so that it stays in view; the recording
        // keeps the distance travelled.
        std::vector<double> row = m_latest.row;
        const core::Skeleton& skeleton = m_document->skeleton();
        if (skeleton.jointCount() > 0)
            for (int axis : {0, 2})
                if (const int c = skeleton.joint(0).positionColumn[static_cast<std::size_t>(axis)];
                    c >= 0 && static_cast<std::size_t>(c) < row.size())
                    row[static_cast<std::size_t>(c)] = 0.0;
        m_document->setLiveFrame(0, row);
        std::vector<double> angles(core::kAngleColumnCount);
        // No unwrapping against the previous pose: live angles stay within ±180° (a knee or hip never nears it).
        core::computeClinicalAngles(m_calibration, m_document->poses().rotations(0), nullptr, angles.data());
        m_angles = std::move(angles);
        emit livePose(static_cast<double>(m_latest.sequence) * frameTimeSeconds(), m_angles);
    }
    if (m_sinceStatus.elapsed() < kStatusEveryMs) return;
    m_sinceStatus.restart();
    m_status = m_session->status();
    m_counters = m_session->counters();
    m_deviceStatus = m_session->deviceStatus();
    m_latencyP99Ms = m_session->latency().p99Us / 1000.0;
    if (!m_status.message.empty()) m_message = fromStd(m_status.message);
    if (!m_status.error.empty()) m_message = fromStd(m_status.error);
    const bool finished = m_status.recordingsFinished > m_finishedSeen;
    m_finishedSeen = m_status.recordingsFinished;
    emit statusChanged();
    if (finished && !m_recordingPath.isEmpty()) {
        const QString path = m_recordingPath;
        disconnectDevice();
        say(tr("Recorded %1: opening it for review.").arg(path));
        emit recordingFinished(path);
    }
}

}  // namespace kinema::ui
