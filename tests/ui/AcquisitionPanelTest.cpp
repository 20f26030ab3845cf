// The Acquisition panel as a physiotherapist uses it, on the software suit in real time: connect (the
// emulator is offered and labelled when no suit is plugged in), the live figure moves, calibrate standing
// still, record, stop, and the recording opens for review.

#include <cmath>

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "core/SuitBody.h"
#include "io/Bvh.h"
#include "ui/UiTestSupport.h"
#include "ui/acquisition/AcquisitionModel.h"
#include "ui/acquisition/AcquisitionPanel.h"
#include "ui/acquisition/LiveTraces.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"

namespace {

using kinema::test::waitUntil;
using namespace kinema;

struct Fixture {
    ui::Document document;
    ui::ViewState viewState{&document};
    ui::AcquisitionModel model{&document};
    ui::AcquisitionPanel panel{&model, &viewState};
};

TEST(AcquisitionPanel, OffersTheSoftwareSuitLabelledAsSuch) {
    Fixture f;
    ASSERT_GE(f.panel.deviceList().count(), 1);
    const QString last = f.panel.deviceList().itemText(f.panel.deviceList().count() - 1);
    EXPECT_TRUE(last.contains(QStringLiteral("emulator"))) << last.toStdString();
    EXPECT_FALSE(f.panel.calibrateButton().isEnabled()) << "nothing to calibrate before connecting";
    EXPECT_FALSE(f.panel.recordButton().isEnabled());
    EXPECT_EQ(f.panel.counterText(QStringLiteral("rate")), QStringLiteral("–"));
}

TEST(AcquisitionPanel, LiveSessionCalibratesRecordsAndOpensTheRecording) {
    Fixture f;
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    f.panel.deviceList().setCurrentIndex(f.panel.deviceList().count() - 1);  // the software suit
    f.panel.connectButton().click();
    ASSERT_TRUE(f.model.isConnected()) << f.model.message().toStdString();
    ASSERT_TRUE(f.document.isLive());
    EXPECT_EQ(f.document.frameCount(), 1);

    // Streaming: the counters fill; the figure moves once the suit is calibrated.
    ASSERT_TRUE(waitUntil([&] { return f.model.counters().rateHz > 60.0; }, 10000)) << f.model.message().toStdString();
    ASSERT_TRUE(waitUntil([&] { return f.panel.counterText(QStringLiteral("rate")).endsWith(QStringLiteral("Hz")); }, 2000));
    EXPECT_EQ(f.panel.counterText(QStringLiteral("lost")), QStringLiteral("0"));

    // The demo track starts with the patient standing still in the N-pose: calibrate without a countdown.
    ASSERT_TRUE(waitUntil([&] { return f.panel.calibrateButton().isEnabled(); }, 5000));
    f.model.calibrate(core::suit::CalibrationPose::NPose, 0.0, 1.0);
    ASSERT_TRUE(waitUntil([&] { return f.model.status().calibrated; }, 10000)) << f.model.message().toStdString();

    // Live: poses arrive, the figure's frame changes, the traces fill.
    QSignalSpy frames(&f.document, &ui::Document::framesChanged);
    ASSERT_TRUE(waitUntil([&] { return frames.count() >= 10; }, 10000)) << f.model.message().toStdString();
    EXPECT_GT(f.panel.traces().sampleCount(), 5u);
    EXPECT_TRUE(std::isfinite(f.panel.traces().latest(core::angleColumn(core::ClinicalJoint::Knee, core::Side::Left, 0))));

    const QString out = QDir(dir.path()).filePath(QStringLiteral("walk.bvh"));
    f.panel.outputPath().setText(out);
    ASSERT_TRUE(waitUntil([&] { return f.panel.recordButton().isEnabled(); }, 2000));
    f.panel.recordButton().click();
    ASSERT_TRUE(waitUntil([&] { return f.model.status().recording; }, 5000)) << f.model.message().toStdString();
    ASSERT_TRUE(waitUntil([&] { return f.model.recordedSeconds() >= 1.0; }, 10000));
    QSignalSpy finished(&f.model, &ui::AcquisitionModel::recordingFinished);
    f.panel.recordButton().click();  // Stop
    ASSERT_TRUE(waitUntil([&] { return finished.count() == 1; }, 10000)) << f.model.message().toStdString();
    EXPECT_EQ(finished.at(0).at(0).toString(), out);
    EXPECT_FALSE(f.model.isConnected()) << "stopping ends the session so that the recording can be reviewed";

    // The recording is a BVH Kinema opens, on the suit's skeleton, with its metadata beside it.
    const io::BvhDocument bvh = io::readBvhFile(out.toStdString());
    EXPECT_GE(bvh.motion.frameCount(), 100u);
    EXPECT_EQ(bvh.skeleton.jointCount(), core::suit::makeSuitSkeleton(170.0).jointCount());
    EXPECT_TRUE(QFileInfo::exists(out + QStringLiteral(".recording.json")));
}

TEST(AcquisitionPanel, RefusesToOverwriteAFile) {
    Fixture f;
    QTemporaryDir dir;
    const QString existing = QDir(dir.path()).filePath(QStringLiteral("kept.bvh"));
    QFile file(existing);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("not to be overwritten");
    file.close();
    f.panel.deviceList().setCurrentIndex(f.panel.deviceList().count() - 1);
    f.panel.connectButton().click();
    f.model.calibrate(core::suit::CalibrationPose::NPose, 0.0, 1.0);
    ASSERT_TRUE(waitUntil([&] { return f.model.status().calibrated; }, 10000)) << f.model.message().toStdString();
    f.panel.outputPath().setText(existing);
    ASSERT_TRUE(waitUntil([&] { return f.panel.recordButton().isEnabled(); }, 2000));
    f.panel.recordButton().click();
    EXPECT_FALSE(f.model.isRecording());
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll(), QByteArray("not to be overwritten"));
    f.model.disconnectDevice();
}

}  // namespace
