#include "ui/scene/Scene.h"

#include <QFileInfo>
#include <QString>

#include "ui/scene/SceneAccess.h"
#include "core/ClinicalAnalysis.h"
#include "ui/scene/SceneImpl.h"

namespace kinema::ui {
namespace {

/// A font file with the Chinese, Japanese and Korean glyphs that VTK's own (embedded) fonts lack, for the
/// caption when a joint or a word of the program's language needs them; empty when none is installed. The
/// Debian packages' files, in order: WenQuanYi Micro Hei (fonts-wqy-microhei, tools/packages.txt), Noto
/// Sans CJK (fonts-noto-cjk), Droid Sans Fallback (fonts-droid-fallback).
const std::string& wideScriptFontFile() {
    static const std::string file = [] {
        for (const char* f : {"/usr/share/fonts/truetype/wqy/wqy-microhei.ttc",
                              "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
                              "/usr/share/fonts/truetype/droid/DroidSansFallbackFull.ttf"})
            if (QFileInfo::exists(QString::fromLatin1(f))) return std::string(f);
        return std::string();
    }();
    return file;
}

/// True when `utf8` has a character beyond Latin-1 (VTK's embedded fonts stop there).
bool needsWideScriptFont(const std::string& utf8) {
    for (const QChar c : QString::fromStdString(utf8))
        if (c.unicode() > 0xFF) return true;
    return false;
}

}  // namespace

Scene::Impl::Impl() {
    // A plain background: a gradient is one more full-window pass, 2.5-3 ms a frame on llvmpipe at
    // 1280x800 (RenderBench), a third of the frame budget.
    renderer->SetBackground(0.89, 0.90, 0.925);
    buildSelection();
    vtkNew<vtkPolyDataMapper> tm;
    tm->SetInputData(trailPoly);
    trail->SetMapper(tm);
    trail->GetProperty()->SetColor(0xCC / 255.0, 0x79 / 255.0, 0xA7 / 255.0);
    trail->GetProperty()->LightingOff();
    trail->VisibilityOff();
    caption->GetTextProperty()->SetColor(0.08, 0.08, 0.1);
    caption->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
    caption->GetTextProperty()->SetBackgroundOpacity(0.75);
    caption->GetTextProperty()->SetFontFamilyToCourier();
    caption->GetTextProperty()->SetVerticalJustificationToTop();
    caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    caption->SetPosition(0.012, 0.985);
    caption->VisibilityOff();
    vtkNew<vtkRegularPolygonSource> disc;
    disc->SetNumberOfSides(40);
    disc->SetRadius(1.0);
    disc->SetNormal(0.0, 1.0, 0.0);
    disc->GeneratePolylineOff();
    for (auto& c : contacts) {
        vtkNew<vtkPolyDataMapper> cm;
        cm->SetInputConnection(disc->GetOutputPort());
        c->SetMapper(cm);
        c->GetProperty()->LightingOff();
        c->PickableOff();
        c->VisibilityOff();
        renderer->AddActor(c);
    }
    renderer->AddActor(grid);
    renderer->AddActor(trail);
    renderer->AddActor2D(caption);
    applyPixelScale();
}

BodyActors& Scene::Impl::body(BodyModel m) {
    auto& slot = bodies[static_cast<std::size_t>(m)];
    if (!slot) {
        const glm::dvec3* p0 = poses->positions(0);
        const glm::dquat* r0 = poses->rotations(0);
        switch (m) {
            case BodyModel::Lines:
                slot = detail::makeLineBody(skeleton, bones, sizes, p0, r0);
                break;
            case BodyModel::Surfaces:
                slot = detail::makeSurfaceBody(skeleton, bones, sizes, p0, r0);
                break;
            case BodyModel::Mesh:
                slot = detail::makeMeshBody(skeleton, bones, sizes, p0, r0);
                break;
        }
        slot->addTo(renderer);
        slot->setVisible(false, false);
        slot->setPixelScale(pixelScale);
    }
    return *slot;
}

core::Bounds Scene::Impl::frameBounds(int f) const {
    core::Bounds b{glm::dvec3(1e300), glm::dvec3(-1e300)};
    const glm::dvec3* p = poses->positions(static_cast<std::size_t>(f));
    for (int j = 0; j < poses->jointCount(); ++j) {
        if (sizes.hidden(j)) continue;
        b.min = glm::min(b.min, p[j]);
        b.max = glm::max(b.max, p[j]);
    }
    return b;
}

void Scene::Impl::buildGrid() {
    const double h = sizes.height;
    // A round spacing (1, 2 or 5 x 10^k file units) near a third of the height.
    const double decade = std::pow(10.0, std::floor(std::log10(h / 3.0)));
    double step = decade;
    for (double m : {2.0, 5.0})
        if (decade * m <= h / 3.0) step = decade * m;
    const double x0 = std::floor((motionBounds.min.x - h) / step) * step;
    const double x1 = std::ceil((motionBounds.max.x + h) / step) * step;
    const double z0 = std::floor((motionBounds.min.z - h) / step) * step;
    const double z1 = std::ceil((motionBounds.max.z + h) / step) * step;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    const double y = sizes.floorY;
    auto line = [&](double ax, double az, double bx, double bz) {
        const vtkIdType a = pts->InsertNextPoint(ax, y, az);
        const vtkIdType b = pts->InsertNextPoint(bx, y, bz);
        const vtkIdType ids[2] = {a, b};
        lines->InsertNextCell(2, ids);
    };
    const int maxLines = 400;
    int n = 0;
    for (double x = x0; x <= x1 + 0.5 * step && n < maxLines; x += step, ++n) line(x, z0, x, z1);
    n = 0;
    for (double z = z0; z <= z1 + 0.5 * step && n < maxLines; z += step, ++n) line(x0, z, x1, z);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    grid->SetMapper(mapper);
    grid->GetProperty()->SetColor(0.55, 0.58, 0.62);
    grid->GetProperty()->LightingOff();
    grid->PickableOff();
}

void Scene::Impl::applyPixelScale() {
    const auto s = static_cast<float>(pixelScale);
    // Whole pixels for the thin grid: a fractional width blurs it.
    grid->GetProperty()->SetLineWidth(std::max(1.0f, std::round(s)));
    trail->GetProperty()->SetLineWidth(3.0f * s);
    caption->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(15.0 * pixelScale)));
    label->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(kLabelFontSize * pixelScale)));
    for (auto& b : bodies)
        if (b) b->setPixelScale(pixelScale);
}

void Scene::Impl::updateColours() {
    if (!poses) return;
    std::vector<Rgb> colours(static_cast<std::size_t>(skeleton.jointCount()));
    for (std::size_t j = 0; j < colours.size(); ++j) {
        const RangeState s = j < states.size() ? states[j] : RangeState::NotAnalysed;
        const QColor c = rangeStateColor(s);
        colours[j] = {static_cast<std::uint8_t>(c.red()), static_cast<std::uint8_t>(c.green()),
                      static_cast<std::uint8_t>(c.blue())};
    }
    for (auto& b : bodies)
        if (b) b->setColours(colours);
}

void Scene::Impl::updateTrail() {
    if (trailJoints.empty() || !poses) {
        trail->VisibilityOff();
        return;
    }
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> cells;
    const int first = std::max(0, frame - trailFrames);
    for (int j : trailJoints) {
        if (j < 0 || j >= poses->jointCount()) continue;
        cells->InsertNextCell(frame - first + 1);
        for (int f = first; f <= frame; ++f) {
            const glm::dvec3& p = poses->position(static_cast<std::size_t>(f), j);
            cells->InsertCellPoint(pts->InsertNextPoint(p.x, p.y, p.z));
        }
    }
    trailPoly->SetPoints(pts);
    trailPoly->SetLines(cells);
    trail->VisibilityOn();
}

void Scene::Impl::updateFrameGeometry() {
    if (!poses) return;
    const auto f = static_cast<std::size_t>(frame);
    body(model).update(poses->positions(f), poses->rotations(f));
    updateSelection();
    updateTrail();
    if (follow) {
        const glm::dvec3 root = poses->position(f, pelvis);
        glm::dvec3 d = root - followAnchor;
        d.y = 0.0;
        vtkCamera* cam = renderer->GetActiveCamera();
        double fp[3], pos[3];
        cam->GetFocalPoint(fp);
        cam->GetPosition(pos);
        cam->SetFocalPoint(fp[0] + d.x, fp[1], fp[2] + d.z);
        cam->SetPosition(pos[0] + d.x, pos[1], pos[2] + d.z);
        followAnchor = root;
    }
    renderer->ResetCameraClippingRange();
}

Scene::Scene() : m_impl(std::make_unique<Impl>()) {}
Scene::~Scene() = default;

void Scene::clear() {
    for (auto& b : m_impl->bodies)
        if (b) b->removeFrom(m_impl->renderer);
    m_impl->bodies = {};
    m_impl->poses = nullptr;
    m_impl->grid->VisibilityOff();
    m_impl->ring->VisibilityOff();
    m_impl->label->VisibilityOff();
    for (auto& c : m_impl->contacts) c->VisibilityOff();
    m_impl->trail->VisibilityOff();
    m_impl->caption->VisibilityOff();
}

void Scene::setSkeleton(const core::Skeleton& skeleton, const core::PoseCache& poses) {
    clear();
    Impl& d = *m_impl;
    if (poses.frameCount() == 0 || poses.jointCount() == 0) return;
    d.skeleton = skeleton;
    d.poses = &poses;
    d.frame = 0;
    d.selected = -1;
    d.states.clear();
    d.trailJoints.clear();
    // The pelvis (Follow tracks it) and the roots that carry no motion (not drawn, not framed).
    d.roles = core::findRoles(skeleton, poses).roles;
    d.pelvis = d.roles.has(core::Role::Pelvis) ? d.roles.joint(core::Role::Pelvis) : 0;
    d.sizes.hiddenJoints.clear();
    {
        const core::Bounds all = d.frameBounds(0);
        const double extent = std::max(all.extent(), 1e-9);
        d.sizes.hiddenJoints = detail::motionlessRoots(skeleton, poses, d.pelvis, extent);
    }
    // Bounds of the motion from up to 240 evenly spaced frames.
    const std::size_t n = poses.frameCount();
    const std::size_t stride = std::max<std::size_t>(1, n / 240);
    d.motionBounds = d.frameBounds(0);
    for (std::size_t f = 0; f < n; f += stride) {
        const core::Bounds fb = d.frameBounds(static_cast<int>(f));
        d.motionBounds.min = glm::min(d.motionBounds.min, fb.min);
        d.motionBounds.max = glm::max(d.motionBounds.max, fb.max);
    }
    const core::Bounds b0 = d.frameBounds(0);
    const glm::dvec3 e0 = b0.max - b0.min;
    double height = std::max(e0.y, 0.6 * std::max(e0.x, e0.z));
    if (height <= 0.0) height = 1.0;
    d.sizes.height = height;
    d.sizes.jointRadius = 0.022 * height;
    d.sizes.boneRadius = 0.016 * height;
    d.sizes.floorY = d.motionBounds.min.y;
    d.bones = detail::drawableBones(skeleton, poses.positions(0), d.sizes);
    // A motion that travels (walking) is followed; one that stays in place is framed whole.
    const glm::dvec3 travel = d.motionBounds.max - d.motionBounds.min;
    d.follow = std::max(travel.x, travel.z) > 1.5 * height;
    {
        const std::size_t last = poses.frameCount() ? poses.frameCount() - 1 : 0;
        glm::dvec3 walk = poses.position(last, d.pelvis) - poses.position(0, d.pelvis);
        walk.y = 0.0;
        d.walkDirection = glm::length(walk) > 0.5 * height ? glm::normalize(walk) : glm::dvec3(0.0, 0.0, 1.0);
    }
    d.findBodyFrame();
    d.sizes.roles = d.roles;
    d.buildGrid();
    d.grid->VisibilityOn();
    d.body(d.model).setVisible(true, d.shadow);
    d.updateColours();
    d.updateFrameGeometry();
    d.placeCamera();
}

void Scene::showFrame(int frame) {
    Impl& d = *m_impl;
    if (!d.poses) return;
    d.frame = std::clamp(frame, 0, static_cast<int>(d.poses->frameCount()) - 1);
    d.updateFrameGeometry();
}

int Scene::currentFrame() const {
    return m_impl->frame;
}

void Scene::setBodyModel(BodyModel model) {
    Impl& d = *m_impl;
    d.model = model;
    if (!d.poses) return;
    for (std::size_t i = 0; i < d.bodies.size(); ++i)
        if (d.bodies[i] && static_cast<BodyModel>(i) != model) d.bodies[i]->setVisible(false, false);
    d.body(model).setVisible(true, d.shadow);
    d.updateColours();
    d.updateFrameGeometry();
}

BodyModel Scene::bodyModel() const {
    return m_impl->model;
}

void Scene::setCameraPreset(CameraPreset preset) {
    m_impl->preset = preset;
    m_impl->placeCamera();
}

CameraPreset Scene::cameraPreset() const {
    return m_impl->preset;
}

void Scene::setFollowRoot(bool follow) {
    m_impl->follow = follow;
    m_impl->placeCamera();
}

bool Scene::followRoot() const {
    return m_impl->follow;
}

void Scene::resetCamera() {
    m_impl->placeCamera();
}

void Scene::setSelectedJoint(int joint) {
    m_impl->selected = joint;
    m_impl->updateFrameGeometry();
}

int Scene::selectedJoint() const {
    return m_impl->selected;
}

void Scene::setJointStates(const std::vector<RangeState>& states) {
    if (states == m_impl->states) return;
    m_impl->states = states;
    m_impl->updateColours();
}

void Scene::setTrailJoints(const std::vector<int>& joints, double seconds, double frameTimeSeconds) {
    m_impl->trailJoints = joints;
    m_impl->trailFrames = std::max(1, static_cast<int>(seconds / std::max(frameTimeSeconds, 1e-6)));
    m_impl->updateTrail();
}

void detail::setTextFont(vtkTextProperty* font, const std::string& text, bool courier) {
    // VTK's own fonts for Latin text; a font file with the glyphs for joint names or words in Chinese.
    if (needsWideScriptFont(text) && !wideScriptFontFile().empty()) {
        font->SetFontFamily(VTK_FONT_FILE);
        font->SetFontFile(wideScriptFontFile().c_str());
    } else if (courier) {
        font->SetFontFamilyToCourier();
    } else {
        font->SetFontFamilyToArial();
    }
}

void Scene::setCaption(const std::string& text) {
    detail::setTextFont(m_impl->caption->GetTextProperty(), text, true);
    m_impl->caption->SetInput(text.c_str());
    m_impl->caption->SetVisibility(!text.empty());
}

void Scene::setContactMarks(const std::vector<ContactMark>& marks) {
    Impl& d = *m_impl;
    for (std::size_t i = 0; i < d.contacts.size(); ++i) {
        vtkActor* a = d.contacts[i];
        if (i >= marks.size() || !d.poses) {
            a->VisibilityOff();
            continue;
        }
        const ContactMark& m = marks[i];
        // Just above the floor (and its shadow) so that the disc is not hidden by them; opaque, in the colour a
        // 55 % disc shows over the background. (A translucent actor sends every frame through VTK 9.1's
        // order-independent translucency pass, whose floating-point buffers of the window's size cost a quarter
        // of the first 3840x2160 image on llvmpipe, ExportBench, and time in every frame.)
        a->SetPosition(m.position.x, d.sizes.floorY + 0.004 * d.sizes.height, m.position.z);
        a->SetScale(0.07 * d.sizes.height);
        const double* bg = d.renderer->GetBackground();
        constexpr double kOpacity = 0.55;
        a->GetProperty()->SetColor(kOpacity * m.colour.redF() + (1.0 - kOpacity) * bg[0],
                                   kOpacity * m.colour.greenF() + (1.0 - kOpacity) * bg[1],
                                   kOpacity * m.colour.blueF() + (1.0 - kOpacity) * bg[2]);
        a->VisibilityOn();
    }
}

void Scene::setShadowVisible(bool visible) {
    m_impl->shadow = visible;
    if (m_impl->poses) m_impl->body(m_impl->model).setVisible(true, visible);
}

double Scene::pixelScale() const { return m_impl->pixelScale; }

void Scene::setPixelScale(double scale) {
    m_impl->pixelScale = std::clamp(scale, 0.25, 16.0);
    m_impl->applyPixelScale();
}

void Scene::setGridVisible(bool visible) {
    m_impl->grid->SetVisibility(visible && m_impl->poses);
}

Scene::MeshPartFit Scene::loadMeshPart(int joint, const std::string& path) {
    Impl& d = *m_impl;
    if (!d.poses || joint < 0 || joint >= d.skeleton.jointCount()) throw Error("no joint selected");
    const auto [scale, ratio] = d.body(BodyModel::Mesh).loadPart(joint, path);
    d.body(BodyModel::Mesh).setVisible(d.model == BodyModel::Mesh, d.shadow);
    d.updateFrameGeometry();
    return {scale, ratio};
}

std::string Scene::jointLabel(int joint) const {
    const Impl& d = *m_impl;
    if (!d.poses || joint < 0 || joint >= d.skeleton.jointCount()) return {};
    return d.shownName(joint);
}

int Scene::pickJoint(int x, int y) const {
    Impl& d = *m_impl;
    if (!d.poses) return -1;
    const int* size = d.renderer->GetSize();
    const double vy = size[1] - 1 - y;
    const glm::dvec3* p = d.poses->positions(static_cast<std::size_t>(d.frame));
    int best = -1;
    double bestDistance = 14.0;
    for (int j = 0; j < d.poses->jointCount(); ++j) {
        if (d.sizes.hidden(j)) continue;
        d.renderer->SetWorldPoint(p[j].x, p[j].y, p[j].z, 1.0);
        d.renderer->WorldToDisplay();
        double dp[3];
        d.renderer->GetDisplayPoint(dp);
        const double dist = std::hypot(dp[0] - x, dp[1] - vy);
        if (dist < bestDistance) {
            bestDistance = dist;
            best = j;
        }
    }
    return best;
}

QPointF Scene::projectJoint(int joint) const {
    Impl& d = *m_impl;
    if (!d.poses || joint < 0 || joint >= d.poses->jointCount()) return {};
    const glm::dvec3& p = d.poses->position(static_cast<std::size_t>(d.frame), joint);
    d.renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
    d.renderer->WorldToDisplay();
    double dp[3];
    d.renderer->GetDisplayPoint(dp);
    return QPointF(dp[0], d.renderer->GetSize()[1] - 1 - dp[1]);
}

QSize Scene::viewportSize() const {
    const int* s = m_impl->renderer->GetSize();
    return QSize(s[0], s[1]);
}

void Scene::render() {
    if (m_impl->window) m_impl->window->Render();
}

void Scene::finish() {
    if (m_impl->window) m_impl->window->WaitForCompletion();
}

vtkRenderer* detail::SceneAccess::renderer(Scene& scene) {
    return scene.m_impl->renderer;
}

std::vector<std::pair<int, int>> detail::SceneAccess::drawnBones(const Scene& scene) {
    std::vector<std::pair<int, int>> out;
    for (const detail::Bone& b : scene.m_impl->bones) out.emplace_back(b.from, b.to);
    return out;
}

vtkActor* detail::SceneAccess::selectionRing(Scene& scene) {
    return scene.m_impl->ring;
}

vtkTextActor* detail::SceneAccess::selectionLabel(Scene& scene) {
    return scene.m_impl->label;
}

vtkPolyData* detail::SceneAccess::headShape(Scene& scene) {
    return scene.m_impl->poses ? scene.m_impl->body(scene.m_impl->model).headShape() : nullptr;
}

vtkPolyData* detail::SceneAccess::torsoShape(Scene& scene) {
    return scene.m_impl->poses ? scene.m_impl->body(scene.m_impl->model).torsoShape() : nullptr;
}

void detail::SceneAccess::attach(Scene& scene, vtkRenderWindow* window) {
    Scene::Impl& d = *scene.m_impl;
    if (d.window) {
        d.window->RemoveRenderer(d.renderer);
        d.window->RemoveRenderer(d.overlay);
    }
    d.ownWindow = nullptr;
    d.window = window;
    if (window) d.addRenderers(window);
}

}  // namespace kinema::ui
