#pragma once
// Images of the document's views, for slides and papers (docs/reports.md, "Images"): the 3D figure at a frame
// at any size, also larger than the screen (an own Scene rendered offscreen, drawn as the 3D view draws it:
// the joints in their deviation colours at that frame, the feet in contact marked, lines and text scaled to
// the size), the joint-angle chart and the deviation table (their widgets painted into an image, on any Qt
// platform), written as PNG, JPEG or TIFF by the file's extension with the Software and ImageDescription
// attributes (io/ImageFile.h, atomic); and animations of the figure: a numbered PNG sequence or an animated
// GIF of a frame range or of one gait cycle. `kinema snapshot`, `kinema animate` and File ▸ Export call
// these. UI thread only (VTK renders there); the 3D figure needs OpenGL (a display, or Xvfb).

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

#include "core/Gait.h"
#include "ui/document/ViewState.h"
#include "ui/scene/Scene.h"

namespace kinema::ui {

class Document;
class GaitModel;

/// The longest side of an exported image, pixels.
inline constexpr int kMaxExportSide = 8192;
/// An animation's default rate (frames per second), unless the capture's own is lower.
inline constexpr double kDefaultAnimationFps = 15.0;

/// How the 3D figure is drawn.
struct FigureOptions {
    BodyModel model = BodyModel::Surfaces;
    CameraPreset camera = CameraPreset::Side;
    bool shadow = true;
    /// The deviation states' colour legend in the lower-left corner (as under the 3D view), when the motion
    /// has an analysis.
    bool legend = true;
};

/// The command line's words: "lines", "surfaces", "mesh"; "front", "side", "top".
QString bodyModelName(BodyModel model);
QString cameraPresetName(CameraPreset preset);

/// How much bigger than on screen lines and text are drawn in an image of `size`: its height over 720 pixels,
/// at least 1 (1.5 at 1920x1080, 3 at 3840x2160), so that a large image looks like the view, only sharper.
double exportPixelScale(QSize size);
/// Throws kinema::Error naming `what` when `size` is empty or a side exceeds kMaxExportSide.
void checkExportSize(QSize size, const QString& what);

/// "Kinema 0.1.0": every image's Software attribute.
QString exportSoftware();
/// The capture as a description names it: its file name, or the demo's title ("Demo: Normal walking").
QString captureName(const Document& document);
/// "frame 120 (0-based) of 300, 2.000 s".
QString frameText(const Document& document, int frame);
/// The ImageDescription of a 3D figure: "walk.bvh, frame 120 (0-based) of 300, 2.000 s, surfaces, side view".
QString figureDescription(const Document& document, int frame, const FigureOptions& options);

/// Writes `image` to `path` as PNG, JPEG or TIFF by its extension (case-insensitive), atomically, with
/// exportSoftware() and `description`. Throws kinema::Error naming the path (another extension, a missing
/// folder, a failed write); an existing file is then unchanged and nothing new is left.
void writeImage(const QString& path, const QImage& image, const QString& description);

/// The 3D figure of a document drawn offscreen. Keeps one scene for many frames (an animation).
class FigureRenderer {
public:
    /// `document` (with content) and `gait` (may be null: no contact marks) are not owned; they must outlive
    /// this and keep their content meanwhile.
    FigureRenderer(const Document& document, const GaitModel* gait, const FigureOptions& options);
    ~FigureRenderer();
    FigureRenderer(const FigureRenderer&) = delete;
    FigureRenderer& operator=(const FigureRenderer&) = delete;

    /// Frame `frame` (clamped to the motion) as an image of `size` pixels (RGB). Throws kinema::Error for a
    /// size checkExportSize refuses.
    QImage render(int frame, QSize size);

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

/// The joint-angle chart (ChartView) of `document` as `viewState` shows it (its selection picks the lanes,
/// its range the time span: the whole clip without one; the current frame's line), `gait`'s events drawn
/// when given; `size` pixels, text and lines scaled by exportPixelScale. Throws kinema::Error for a bad size.
QImage renderChart(Document& document, ViewState& viewState, GaitModel* gait, QSize size);
/// The deviation table (DeviationPanel: the table and its caption) of `document`'s analysis, `size` pixels.
/// Throws kinema::Error for a bad size or when the document has no analysis (its reason).
QImage renderTable(const Document& document, QSize size);

/// What an animation of the 3D figure draws.
struct AnimationRequest {
    /// A ".gif" file: an animated GIF. A ".png" file "walk.png": the numbered sequence walk-0001.png,
    /// walk-0002.png, ... (at least four digits).
    QString path;
    QSize size{480, 270};
    FigureOptions figure;
    /// The capture's frames drawn (inclusive; empty: all). Ignored with a cycle.
    FrameRange range;
    /// One gait cycle instead (foot strike to the next, the last frame left out so that a GIF loops
    /// without a jump).
    std::optional<core::GaitCycle> cycle;
    /// Frames per second of the result; 0: a GIF at kDefaultAnimationFps (or the capture's rate when lower),
    /// a PNG sequence every frame of the capture.
    double fps = 0.0;
};

/// The frames an animation draws and how long each shows (seconds; for a GIF, its 1/100 s steps).
struct AnimationPlan {
    std::vector<int> frames;
    double frameSeconds = 0.0;
};
/// Samples `request`'s range or cycle at its rate: frame k at the capture time k * frameSeconds from the
/// start (the nearest frame). Throws kinema::Error for a range outside the motion, a bad rate (more than the
/// capture's, above 50 for a GIF, or not positive), or a path that is neither .gif nor .png.
AnimationPlan planAnimation(const Document& document, const AnimationRequest& request);
/// The N-th (1-based) gait cycle of `side` found by `gait`. Throws kinema::Error saying why there is none
/// (no gait analysis, no cycle of that side: the analysis's own message, fewer cycles than N).
core::GaitCycle gaitCycle(const GaitModel& gait, core::Side side, int number);
/// "walk-0007.png" for frame 7 (1-based) of `count` from "walk.png".
QString sequencePath(const QString& path, int index, int count);

/// Progress of a long export: (frames done, frames in all; for a GIF the frames encoded, asked also while
/// waiting for the encoders); false cancels it. Called on the calling thread.
using ExportProgress = std::function<bool(int done, int total)>;

/// Draws the animation and writes it; returns the files written. Each PNG is written atomically; the GIF
/// appears only once complete. Cancelled by `progress` it throws kinema::CancelledError and failing
/// kinema::Error naming the file; either way nothing of it is left (the PNGs it wrote are removed again).
QStringList exportAnimation(const Document& document, const GaitModel* gait, const AnimationRequest& request,
                            const ExportProgress& progress = {});

}  // namespace kinema::ui
