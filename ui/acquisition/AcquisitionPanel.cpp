#include "ui/acquisition/AcquisitionPanel.h"

#include <cmath>

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "core/SuitBody.h"
#include "ui/acquisition/AcquisitionModel.h"
#include "ui/acquisition/LiveTraces.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {
namespace {

namespace status = core::suit::status;

QString defaultRecordingPath() {
    const QString folder = QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                               .filePath(QStringLiteral("Kinema recordings"));
    return QDir(folder).filePath(QStringLiteral("recording-%1.bvh")
                                     .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
}

QString stateText(io::suit::SessionState s) {
    using S = io::suit::SessionState;
    switch (s) {
    case S::Idle: return AcquisitionPanel::tr("not connected");
    case S::Connecting: return AcquisitionPanel::tr("connecting…");
    case S::Streaming: return AcquisitionPanel::tr("streaming: calibrate to see the figure move and to record");
    case S::Calibrating: return AcquisitionPanel::tr("calibrating: stand still");
    case S::Calibrated: return AcquisitionPanel::tr("calibrated: ready to record");
    case S::Recording: return AcquisitionPanel::tr("recording");
    case S::Disconnected: return AcquisitionPanel::tr("disconnected: looking for the suit again");
    case S::Ended: return AcquisitionPanel::tr("the log has ended");
    case S::Stopped: return AcquisitionPanel::tr("stopped");
    }
    return {};
}

QLabel* valueLabel(const QString& tooltip) {
    auto* l = new QLabel(QStringLiteral("–"));
    l->setToolTip(tooltip);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

QString elapsedText(double seconds) {
    const int whole = static_cast<int>(seconds);
    return QStringLiteral("%1:%2.%3")
        .arg(whole / 60, 2, 10, QLatin1Char('0'))
        .arg(whole % 60, 2, 10, QLatin1Char('0'))
        .arg(static_cast<int>((seconds - whole) * 10.0));
}

}  // namespace

AcquisitionPanel::AcquisitionPanel(AcquisitionModel* model, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_model(model), m_viewState(viewState) {
    // Two columns in the order of the work: connect and calibrate on the left, record and watch the
    // counters on the right, so that a short dock shows every control.
    auto* controls = new QWidget;
    auto* columns = new QHBoxLayout(controls);
    columns->setContentsMargins(0, 0, 0, 0);
    auto* column = new QVBoxLayout;
    auto* second = new QVBoxLayout;
    columns->addLayout(column);
    columns->addLayout(second);

    // The suit.
    auto* suitBox = new QGroupBox(tr("Suit"));
    auto* suit = new QGridLayout(suitBox);
    m_devices = new QComboBox;
    m_devices->setToolTip(tr("The suits found on USB; the software suit (emulator) is always offered and says so."));
    m_devices->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_devices->setMinimumContentsLength(14);
    m_refresh = new QPushButton(tr("Refresh"));
    m_refresh->setToolTip(tr("Look for suits on USB again"));
    m_height = new QDoubleSpinBox;
    m_height->setRange(80.0, 230.0);
    m_height->setDecimals(0);
    m_height->setSuffix(tr(" cm"));
    m_height->setValue(QSettings().value(QStringLiteral("acquisition/heightCm"), 170.0).toDouble());
    m_height->setToolTip(tr("The patient's standing height: sizes the recorded skeleton"));
    m_connect = new QPushButton(tr("Connect"));
    m_state = new QLabel(tr("not connected"));
    m_state->setWordWrap(true);
    m_battery = valueLabel(tr("Battery charge (percent and volts) and the radio link, from the suit's status report"));
    auto* dots = new QHBoxLayout;
    dots->setSpacing(2);
    for (int s = 0; s < core::suit::kSensorCount; ++s) {
        auto* dot = new QLabel(QStringLiteral("●"));
        dot->setToolTip(shownSensorName(core::suit::sensorSlot(s)));
        m_sensorDots[static_cast<std::size_t>(s)] = dot;
        dots->addWidget(dot);
    }
    dots->addStretch(1);
    suit->addWidget(new QLabel(tr("Device")), 0, 0);
    suit->addWidget(m_devices, 0, 1);
    suit->addWidget(m_refresh, 0, 2);
    suit->addWidget(new QLabel(tr("Height")), 1, 0);
    suit->addWidget(m_height, 1, 1);
    suit->addWidget(m_connect, 1, 2);
    suit->addWidget(new QLabel(tr("State")), 2, 0);
    suit->addWidget(m_state, 2, 1, 1, 2);
    suit->addWidget(new QLabel(tr("Battery")), 3, 0);
    suit->addWidget(m_battery, 3, 1, 1, 2);
    suit->addWidget(new QLabel(tr("Sensors")), 4, 0);
    suit->addLayout(dots, 4, 1, 1, 2);
    suit->setColumnStretch(1, 1);
    column->addWidget(suitBox);

    // Calibration.
    auto* calBox = new QGroupBox(tr("Calibration"));
    auto* cal = new QGridLayout(calBox);
    m_pose = new QComboBox;
    m_pose->addItem(tr("N-pose (arms at the sides)"), static_cast<int>(core::suit::CalibrationPose::NPose));
    m_pose->addItem(tr("T-pose (arms out)"), static_cast<int>(core::suit::CalibrationPose::TPose));
    m_pose->setToolTip(tr("The pose the patient stands in while the suit calibrates; it becomes the recording's zero (neutral)"));
    m_countdown = new QDoubleSpinBox;
    m_countdown->setRange(0.0, 10.0);
    m_countdown->setDecimals(0);
    m_countdown->setValue(3.0);
    m_countdown->setSuffix(tr(" s"));
    m_countdown->setToolTip(tr("Time to get into the pose before the three seconds of standing still begin"));
    m_calibrate = new QPushButton(tr("Calibrate"));
    m_calibrate->setToolTip(tr("Stand still in the pose for three seconds; a moving patient is refused and told which sensor moved"));
    m_heading = new QPushButton(tr("Reset heading"));
    m_heading->setToolTip(tr("The patient faces forward and stands still: corrects the heading (yaw drift) without a new calibration"));
    m_calibrationProgress = new QProgressBar;
    m_calibrationProgress->setRange(0, 100);
    m_calibrationProgress->setTextVisible(true);
    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    cal->addWidget(new QLabel(tr("Pose")), 0, 0);
    cal->addWidget(m_pose, 0, 1, 1, 2);
    cal->addWidget(new QLabel(tr("Countdown")), 1, 0);
    cal->addWidget(m_countdown, 1, 1);
    cal->addWidget(m_calibrate, 1, 2);
    cal->addWidget(m_calibrationProgress, 2, 0, 1, 2);
    cal->addWidget(m_heading, 2, 2);
    cal->addWidget(m_message, 3, 0, 1, 3);
    cal->setColumnStretch(1, 1);
    column->addWidget(calBox);
    column->addStretch(1);

    // Recording.
    auto* recBox = new QGroupBox(tr("Recording"));
    auto* rec = new QGridLayout(recBox);
    m_output = new QLineEdit(defaultRecordingPath());
    m_output->setToolTip(tr("The BVH file the recording is written to; its raw report log and metadata go beside it"));
    m_browse = new QPushButton(tr("Browse…"));
    m_record = new QPushButton(tr("Record"));
    m_record->setToolTip(tr("Start recording (the suit must be calibrated); press again to stop and open the recording for review"));
    m_elapsed = new QLabel(elapsedText(0.0));
    m_elapsed->setToolTip(tr("Time recorded (minutes:seconds), from the suit's own clock"));
    QFont big = m_elapsed->font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    big.setBold(true);
    m_elapsed->setFont(big);
    rec->addWidget(m_output, 0, 0, 1, 2);
    rec->addWidget(m_browse, 0, 2);
    rec->addWidget(m_record, 1, 0);
    rec->addWidget(m_elapsed, 1, 1, 1, 2);
    rec->setColumnStretch(1, 1);
    second->addWidget(recBox);

    // Counters.
    auto* countBox = new QGroupBox(tr("Counters"));
    auto* counts = new QFormLayout(countBox);
    m_rate = valueLabel(tr("Frames per second arriving from the suit (by the suit's clock)"));
    m_lost = valueLabel(tr("Frames the suit sent that never arrived (sequence gaps); the recording interpolates short gaps and flags them"));
    m_crc = valueLabel(tr("Reports refused because their checksum (CRC-16) was wrong"));
    m_stale = valueLabel(tr("Sensor samples marked stale (not updated in their frame, or their chunk was lost)"));
    m_reconnects = valueLabel(tr("Times the suit was found again after it went away"));
    m_latency = valueLabel(tr("From reading a report to its pose being ready for the view, 99th percentile"));
    counts->addRow(tr("Rate"), m_rate);
    counts->addRow(tr("Lost frames"), m_lost);
    counts->addRow(tr("CRC errors"), m_crc);
    counts->addRow(tr("Stale samples"), m_stale);
    counts->addRow(tr("Reconnections"), m_reconnects);
    counts->addRow(tr("Latency (p99)"), m_latency);
    second->addWidget(countBox);
    second->addStretch(1);

    // The controls scroll on a small screen; the traces take the rest.
    auto* scroll = new QScrollArea;
    scroll->setWidget(controls);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(controls->sizeHint().width() + 16);
    m_traces = new LiveTraces;
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(scroll, 0);
    layout->addWidget(m_traces, 1);

    connect(m_refresh, &QPushButton::clicked, m_model, &AcquisitionModel::refreshDevices);
    connect(m_model, &AcquisitionModel::devicesChanged, this, &AcquisitionPanel::showDevices);
    connect(m_connect, &QPushButton::clicked, this, &AcquisitionPanel::onConnect);
    connect(m_calibrate, &QPushButton::clicked, this, &AcquisitionPanel::onCalibrate);
    connect(m_heading, &QPushButton::clicked, m_model, &AcquisitionModel::resetHeading);
    connect(m_record, &QPushButton::clicked, this, &AcquisitionPanel::onRecord);
    connect(m_browse, &QPushButton::clicked, this, &AcquisitionPanel::browseOutput);
    connect(m_height, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [](double v) { QSettings().setValue(QStringLiteral("acquisition/heightCm"), v); });
    connect(m_model, &AcquisitionModel::statusChanged, this, &AcquisitionPanel::showStatus);
    connect(m_model, &AcquisitionModel::connectionChanged, this, [this](bool connected) {
        if (connected) m_traces->clear();
        showStatus();
    });
    connect(m_model, &AcquisitionModel::livePose, this,
            [this](double t, const std::vector<double>& angles) { m_traces->push(t, angles.data()); });
    connect(m_model, &AcquisitionModel::recordingFinished, this, [this] { m_output->setText(defaultRecordingPath()); });
    connect(m_viewState, &ViewState::normSetChanged, this, [this] { m_traces->setNormSet(m_viewState->normSet()); });
    connect(m_viewState, &ViewState::selectionChanged, this, &AcquisitionPanel::followSelection);
    m_traces->setNormSet(m_viewState->normSet());
    showDevices();
    showStatus();
}

QString AcquisitionPanel::counterText(const QString& name) const {
    const std::pair<const char*, QLabel*> labels[] = {{"rate", m_rate},       {"lost", m_lost},
                                                      {"crc", m_crc},         {"stale", m_stale},
                                                      {"reconnects", m_reconnects}, {"latency", m_latency}};
    for (const auto& [n, l] : labels)
        if (name == QLatin1String(n)) return l->text();
    return {};
}

void AcquisitionPanel::showDevices() {
    const int keep = m_devices->currentIndex();
    m_devices->clear();
    for (const SuitChoice& c : m_model->devices()) {
        m_devices->addItem(c.label);
        m_devices->setItemData(m_devices->count() - 1, c.tooltip, Qt::ToolTipRole);
    }
    m_devices->setCurrentIndex(keep >= 0 && keep < m_devices->count() ? keep : 0);
    if (!m_model->enumerationError().isEmpty())
        m_devices->setToolTip(tr("Looking for suits on USB failed: %1").arg(m_model->enumerationError()));
}

void AcquisitionPanel::onConnect() {
    if (m_model->isConnected()) {
        if (m_model->isRecording()) m_model->stopRecording();
        m_model->disconnectDevice();
        return;
    }
    m_model->connectDevice(m_devices->currentIndex(), m_height->value());
}

void AcquisitionPanel::onCalibrate() {
    m_model->calibrate(static_cast<core::suit::CalibrationPose>(m_pose->currentData().toInt()), m_countdown->value(), 3.0);
}

void AcquisitionPanel::onRecord() {
    if (m_model->isRecording()) {
        m_model->stopRecording();
        return;
    }
    const QString path = m_output->text().trimmed();
    const QFileInfo info(path);
    if (path.isEmpty() || (!info.absoluteDir().exists() && !QDir().mkpath(info.absolutePath()))) {
        m_message->setText(tr("The folder %1 does not exist and cannot be made: choose another file.").arg(info.absolutePath()));
        return;
    }
    if (info.exists()) {
        m_message->setText(tr("%1 exists already: recordings never overwrite a file, choose another name.").arg(path));
        return;
    }
    m_model->startRecording(path);
}

void AcquisitionPanel::browseOutput() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Record to"), m_output->text(), tr("BVH motion (*.bvh)"));
    if (!path.isEmpty()) m_output->setText(path.endsWith(QLatin1String(".bvh"), Qt::CaseInsensitive) ? path : path + QStringLiteral(".bvh"));
}

void AcquisitionPanel::followSelection() {
    const auto target = m_viewState->selection().clinical;
    if (!target) {
        m_traces->setLanes({{core::ClinicalJoint::Hip, 0}, {core::ClinicalJoint::Knee, 0}, {core::ClinicalJoint::Ankle, 0}});
        return;
    }
    m_traces->setLanes({{target->joint, 0}, {target->joint, 1}, {target->joint, 2}});
}

void AcquisitionPanel::showStatus() {
    const bool connected = m_model->isConnected();
    const io::suit::SessionStatus& st = m_model->status();
    const io::suit::AcquisitionCounters& c = m_model->counters();
    m_connect->setText(connected ? tr("Disconnect") : tr("Connect"));
    m_connect->setToolTip(connected ? tr("Stop the session (a recording under way is finished first)")
                                    : tr("Connect to the chosen suit and show it live"));
    m_devices->setEnabled(!connected);
    m_refresh->setEnabled(!connected);
    m_height->setEnabled(!connected);
    m_state->setText(connected ? stateText(st.state) : tr("not connected"));
    const bool streaming = connected && st.state != io::suit::SessionState::Connecting &&
                           st.state != io::suit::SessionState::Disconnected;
    m_calibrate->setEnabled(streaming && !st.recording);
    m_heading->setEnabled(streaming && st.calibrated && !st.recording);
    m_pose->setEnabled(streaming && !st.recording);
    m_record->setEnabled(connected && (st.calibrated || st.recording || st.state == io::suit::SessionState::Calibrating));
    m_record->setText(st.recording && connected ? tr("Stop") : tr("Record"));
    m_output->setEnabled(!st.recording);
    m_browse->setEnabled(!st.recording);
    m_calibrationProgress->setValue(static_cast<int>(std::lround(st.calibrationProgress * 100.0)));
    m_calibrationProgress->setFormat(st.calibrated ? tr("calibrated (epoch %1)").arg(st.calibrationEpoch) : tr("%p %"));
    m_message->setText(m_model->message());
    m_elapsed->setText(elapsedText(connected ? m_model->recordedSeconds() : 0.0));

    if (const auto& dev = m_model->deviceStatus(); connected && dev) {
        QString text = tr("%1 % (%2 V)").arg(dev->batteryPercent).arg(dev->batteryMillivolts / 1000.0, 0, 'f', 2);
        if (dev->charging) text += tr(", charging");
        if (dev->lowBattery) text += tr(", low: charge the suit");
        text += dev->linkDegraded ? tr("; link degraded") : tr("; link good");
        m_battery->setText(text);
    } else {
        m_battery->setText(QStringLiteral("–"));
    }
    const io::suit::LatestPose& pose = m_model->latestPose();
    for (int s = 0; s < core::suit::kSensorCount; ++s) {
        QLabel* dot = m_sensorDots[static_cast<std::size_t>(s)];
        const std::uint8_t bits = pose.status[static_cast<std::size_t>(s)];
        QColor colour = rangeStateColor(RangeState::NotAnalysed);
        QString state = tr("no data");
        if (connected && c.frames > 0) {
            if (bits & status::kAbsent) colour = rangeStateColor(RangeState::Outside), state = tr("absent");
            else if (bits & status::kStale) colour = rangeStateColor(RangeState::Borderline), state = tr("stale");
            else if (bits & status::kMagneticDisturbance) colour = rangeStateColor(RangeState::Borderline), state = tr("magnetic disturbance");
            else colour = rangeStateColor(RangeState::Within), state = tr("good (accuracy %1 of 3)").arg(bits & status::kAccuracyMask);
        }
        dot->setStyleSheet(QStringLiteral("color: %1").arg(colour.name()));
        dot->setToolTip(tr("%1: %2", "a sensor dot's tooltip: sensor, its state")
                            .arg(shownSensorName(core::suit::sensorSlot(s)), state));
    }
    if (!connected) {
        for (QLabel* l : {m_rate, m_lost, m_crc, m_stale, m_reconnects, m_latency}) l->setText(QStringLiteral("–"));
        return;
    }
    m_rate->setText(tr("%1 Hz").arg(c.rateHz, 0, 'f', 1));
    m_lost->setText(QString::number(c.lostFrames));
    m_crc->setText(QString::number(c.crcErrors));
    m_stale->setText(QString::number(c.staleSensors));
    m_reconnects->setText(QString::number(c.reconnects));
    m_latency->setText(tr("%1 ms").arg(m_model->latencyP99Ms(), 0, 'f', 2));
}

}  // namespace kinema::ui
