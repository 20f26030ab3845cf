#pragma once
// The Acquisition panel: choose a suit (the software suit is offered, and labelled, when none is plugged
// in), connect, see its battery, link and sensors, calibrate standing still (countdown, stillness check),
// reset the heading, record and stop with the elapsed time, the counters (rate, lost frames, CRC errors,
// stale sensors, latency, each with its unit and a tooltip) and the live angle traces against the normal
// range. The work is the AcquisitionModel's; this is its view.

#include <array>

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace kinema::ui {

class AcquisitionModel;
class LiveTraces;
class ViewState;

class AcquisitionPanel : public QWidget {
    Q_OBJECT
public:
    AcquisitionPanel(AcquisitionModel* model, ViewState* viewState, QWidget* parent = nullptr);

    LiveTraces& traces() { return *m_traces; }
    QComboBox& deviceList() { return *m_devices; }
    QPushButton& connectButton() { return *m_connect; }
    QPushButton& calibrateButton() { return *m_calibrate; }
    QPushButton& recordButton() { return *m_record; }
    QLineEdit& outputPath() { return *m_output; }
    /// The text of a counter's value label (for tests): "rate", "lost", "crc", "stale", "reconnects", "latency".
    QString counterText(const QString& name) const;

private:
    void showDevices();
    void showStatus();
    void onConnect();
    void onCalibrate();
    void onRecord();
    void browseOutput();
    void followSelection();

    AcquisitionModel* m_model;
    ViewState* m_viewState;
    QComboBox* m_devices;
    QPushButton* m_refresh;
    QDoubleSpinBox* m_height;
    QPushButton* m_connect;
    QLabel* m_state;
    QLabel* m_battery;
    std::array<QLabel*, 17> m_sensorDots{};
    QComboBox* m_pose;
    QDoubleSpinBox* m_countdown;
    QPushButton* m_calibrate;
    QPushButton* m_heading;
    QProgressBar* m_calibrationProgress;
    QLabel* m_message;
    QLineEdit* m_output;
    QPushButton* m_browse;
    QPushButton* m_record;
    QLabel* m_elapsed;
    QLabel* m_rate;
    QLabel* m_lost;
    QLabel* m_crc;
    QLabel* m_stale;
    QLabel* m_reconnects;
    QLabel* m_latency;
    LiveTraces* m_traces;
};

}  // namespace kinema::ui
