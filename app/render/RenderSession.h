#pragma once
// What a drawing command needs before it draws: a QApplication (made here, on Qt's offscreen platform, when
// the process has none: no window ever shows), whether the 3D figure can be drawn (VTK renders through the
// display's OpenGL: none without one), and the motion loaded and analysed exactly as the program does.

#include <memory>
#include <ostream>
#include <string>

class QApplication;

namespace kinema::ui {
class Document;
class GaitModel;
}

namespace kinema::cli {

class RenderSession {
public:
    RenderSession();
    ~RenderSession();
    RenderSession(const RenderSession&) = delete;
    RenderSession& operator=(const RenderSession&) = delete;

    /// True when the 3D figure can be drawn (a display, the user's or the relaunch's own Xvfb).
    static bool can3D();
    /// Why it cannot, one sentence for stderr (empty when it can).
    static std::string no3DReason();

private:
    std::unique_ptr<QApplication> m_app;  ///< null when the process already had one (tests)
};

/// A motion opened and analysed as the program opens it: `source` is a BVH file, a curve set (.cset) or
/// "demo:NAME"; `norms` a built-in norm set id or a norm JSON file (empty: the default, AAOS). With
/// `withGait`, the gait analysis is made too (gait()). Throws kinema::Error naming the file and what was
/// wrong (unreadable, unknown norm set; no clinical angles unless `warnings` is given: then the motion is
/// still loaded, without an analysis, its figure drawn with every joint "not analysed", and a warning saying
/// why goes to `warnings`).
struct LoadedMotion {
    std::unique_ptr<ui::Document> document;
    std::unique_ptr<ui::GaitModel> gait;  ///< null without withGait
    LoadedMotion();
    ~LoadedMotion();
    LoadedMotion(LoadedMotion&&) noexcept;
    LoadedMotion& operator=(LoadedMotion&&) noexcept;
};
LoadedMotion loadMotion(const std::string& source, const std::string& norms, bool withGait,
                        std::ostream* warnings = nullptr);

/// Refuses an output whose folder does not exist (or is not a folder), before any work: kinema::IoError
/// naming it.
void checkOutputFolder(const std::string& path);

/// Applies the curves of the curve set `setPath` as an edit, one undo step as in the program: a gait-cycle
/// set onto a gait made from a curve set (a demo gait), a set in clip seconds onto a capture (keys over its
/// time); then analyses the edited motion again (and its gait). Throws kinema::Error naming the file when
/// it cannot be read or does not fit the motion.
void applyCurveSet(LoadedMotion& loaded, const std::string& setPath);
/// After an edit of `loaded`'s document: its analysis (and gait analysis) made again, waited for.
void analyseAgain(LoadedMotion& loaded);

}  // namespace kinema::cli
