#include "ui/document/MotionAnalysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <QCoreApplication>

#include "core/Rounding.h"
#include "io/JointMappingFile.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {
namespace {

/// The analysis's failure in the program's language ("No clinical angles: %1"), as the document keeps it.
std::string noAngles(const QString& why) {
    return QCoreApplication::translate("kinema::ui::MotionAnalysis", "No clinical angles: %1").arg(why).toStdString();
}

/// Columns `text` takes in a monospaced font: two for the wide characters of Chinese, Japanese, Korean.
int columnsOf(const QString& text) {
    int n = 0;
    for (const QChar c : text) n += c.unicode() >= 0x1100 ? 2 : 1;
    return n;
}

}  // namespace

AnalysisResult MotionAnalysis::create(const core::Skeleton& skeleton, const core::Motion& motion,
                                     const core::PoseCache& poses, std::shared_ptr<const core::NormSet> norms,
                                     const AnalysisChoices& choices) {
    if (!norms) return {nullptr, noAngles(QCoreApplication::translate("kinema::ui::MotionAnalysis", "no norm set to compare with."))};
    if (poses.frameCount() == 0) return {nullptr, noAngles(QCoreApplication::translate("kinema::ui::MotionAnalysis", "the motion has no frames."))};
    if (motion.frameCount() != poses.frameCount() || poses.jointCount() != skeleton.jointCount())
        return {nullptr, noAngles(QCoreApplication::translate("kinema::ui::MotionAnalysis", "the poses were not computed from this motion."))};
    try {
        // The same steps as the command line (app/cli/CmdAngles.cpp, loadAngleInput).
        core::JointRoleSearch roles = core::findRoles(skeleton, poses);
        if (choices.hasMapping())
            io::applyJointMappingJson(choices.mappingJson, choices.mappingPath, skeleton, roles.roles);
        core::ClinicalAnalysisOptions options;
        options.referenceFrame = choices.referenceFrame;
        options.findGaitCycles = true;  // so that a gait norm can judge them (Analysis menu, table)
        core::ClinicalAnalysis clinical =
            core::analyseClinically(skeleton, motion, poses, roles, norms.get(), options);
        std::vector<std::string> notes = clinical.notes();
        bool any = false;
        for (bool on : clinical.calibration.available) any = any || on;
        if (!any) {
            std::string why;
            for (const std::string& note : notes) why += (why.empty() ? "" : "\n") + note;
            return {nullptr, noAngles(why.empty() ? QCoreApplication::translate("kinema::ui::MotionAnalysis", "no clinical joint found") : QString::fromStdString(why))};
        }
        auto a = std::make_shared<MotionAnalysis>();
        a->m_model = core::MotionAnalysis(std::move(clinical), std::move(norms), skeleton.jointCount());
        a->m_notes = std::move(notes);
        a->m_choices = choices;
        return {std::move(a), {}};
    } catch (const std::exception& e) {
        return {nullptr, noAngles(QString::fromStdString(e.what()))};
    }
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withFrames(const core::FrameRanges& frames,
                                                                 const core::RotationsOfFrame& rotationsOf,
                                                                 std::vector<std::size_t>* left,
                                                                 std::shared_ptr<MotionAnalysis> into) const {
    std::shared_ptr<MotionAnalysis> a = std::move(into);
    if (a)
        *a = *this;  // copy assignment: the vectors keep their memory
    else
        a = std::make_shared<MotionAnalysis>(*this);
    std::vector<std::size_t> rest = a->m_model.updateFrames(frames, rotationsOf);
    if (left) *left = std::move(rest);
    return a;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withFrames(std::size_t first, std::size_t last,
                                                                 const core::PoseCache& poses) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    core::FrameRanges frames;
    frames.add(first, last);
    a->m_model.updateFrames(frames, poses);
    return a;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withNorms(
    std::shared_ptr<const core::NormSet> norms) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    a->m_model.setNorms(std::move(norms));
    return a;
}

std::vector<RangeState> MotionAnalysis::jointStates(int frame) const {
    if (frame < 0)
        return std::vector<RangeState>(static_cast<std::size_t>(m_model.jointCount()),
                                       RangeState::NotAnalysed);
    return m_model.jointStates(static_cast<std::size_t>(frame));
}

std::string MotionAnalysis::caption(const core::Skeleton& skeleton, int joint, int frame) const {
    const auto t = targetOf(joint);
    QString text = QString::fromStdString(skeleton.joint(joint).name);
    if (!t || frame < 0 || static_cast<std::size_t>(frame) >= angles().frameCount()) return text.toStdString();
    text += QStringLiteral(" (%1)").arg(shownJointSide(t->joint, t->side));
    // One line per DOF, the numbers in a column: the names padded to the widest (in monospaced columns).
    constexpr int kNameColumns = 18;
    for (int slot = 0; slot < 3; ++slot) {
        const core::DofId dof{t->joint, t->side, slot};
        const double v = angles().value(static_cast<std::size_t>(frame), dof);
        const QString name = shownDofName(t->joint, slot);
        QString value = localNumber(v, 1);
        value = value.rightJustified(7);
        text += QStringLiteral("\n%1%2 %3 %4  %5")
                    .arg(name, QString(std::max(0, kNameColumns - columnsOf(name)), QLatin1Char(' ')), value,
                         QCoreApplication::translate("kinema::ui::MotionAnalysis", "deg", "unit of the 3D caption's angles"),
                         rangeStateMark(m_model.dofStateAt(dof, static_cast<std::size_t>(frame), v)));
    }
    return text.toStdString();
}

}  // namespace kinema::ui
