// Scene: the selected joint, made obvious. A ring facing the camera around the joint, in magenta with a dark
// rim (no severity colour: those are sky blue, orange, vermilion and grey, ui/document/RangeStateStyle), sized
// from the figure (kRingRadiusHeights of its height), drawn in an overlay layer so that no limb hides it; and
// the joint's shown name beside it ("Left knee (LeftLeg)"), placed at each render from where the ring is drawn.

#include <QString>

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>

#include "ui/document/Vocabulary.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneImpl.h"

namespace kinema::ui {
namespace {

/// The ring's outer radius, a fraction of the figure's height (the joints' spheres are 0.022).
constexpr double kRingRadiusHeights = 0.05;
/// The ring's inner radius and its rim's, fractions of the outer radius.
constexpr double kRingInner = 0.72;
constexpr double kRimOuter = 1.12;
constexpr double kRimInner = 0.62;
/// The ring's colour (magenta) and its rim's (near black).
constexpr unsigned char kRingColour[3] = {0xE0, 0x1F, 0xD0};
constexpr unsigned char kRimColour[3] = {0x20, 0x10, 0x28};
/// Pixels between the ring's edge and the label, at pixel scale 1.
constexpr double kLabelGapPx = 6.0;
constexpr int kRingSegments = 48;

/// An annulus in the XY plane (the follower turns +Z to the camera) of radii inner..outer, in `colour`, at
/// depth `z` (the rim slightly behind the ring).
void addAnnulus(vtkPoints* points, vtkCellArray* cells, vtkUnsignedCharArray* colours, double inner, double outer,
                double z, const unsigned char* colour) {
    const vtkIdType base = points->GetNumberOfPoints();
    for (int k = 0; k < kRingSegments; ++k) {
        const double t = 2.0 * 3.14159265358979323846 * k / kRingSegments;
        points->InsertNextPoint(inner * std::cos(t), inner * std::sin(t), z);
        points->InsertNextPoint(outer * std::cos(t), outer * std::sin(t), z);
    }
    for (int k = 0; k < kRingSegments; ++k) {
        const vtkIdType a = base + 2 * k, b = base + 2 * ((k + 1) % kRingSegments);
        const vtkIdType t1[3] = {a, a + 1, b + 1};
        const vtkIdType t2[3] = {a, b + 1, b};
        cells->InsertNextCell(3, t1);
        cells->InsertNextCell(3, t2);
        colours->InsertNextTypedTuple(colour);
        colours->InsertNextTypedTuple(colour);
    }
}

}  // namespace

void Scene::Impl::placeLabel(vtkObject*, unsigned long, void* clientData, void*) {
    auto& d = *static_cast<Scene::Impl*>(clientData);
    if (!d.label->GetVisibility()) return;
    double centre[3], edge[3];
    d.ring->GetPosition(centre);
    vtkCamera* cam = d.renderer->GetActiveCamera();
    double up[3], dop[3];
    cam->GetViewUp(up);
    cam->GetDirectionOfProjection(dop);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(dop[0], dop[1], dop[2]), glm::dvec3(up[0], up[1], up[2])));
    const double r = d.ring->GetScale()[0] * kRimOuter;
    for (int k = 0; k < 3; ++k) edge[k] = centre[k] + r * right[k];
    auto toDisplay = [&d](const double* w, double* out) {
        d.overlay->SetWorldPoint(w[0], w[1], w[2], 1.0);
        d.overlay->WorldToDisplay();
        d.overlay->GetDisplayPoint(out);
    };
    double c[3], e[3];
    toDisplay(centre, c);
    toDisplay(edge, e);
    const double radiusPx = std::hypot(e[0] - c[0], e[1] - c[1]);
    d.label->SetDisplayPosition(static_cast<int>(std::lround(c[0] + radiusPx + kLabelGapPx * d.pixelScale)),
                                static_cast<int>(std::lround(c[1])));
}

void Scene::Impl::buildSelection() {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    addAnnulus(points, cells, colours, kRimInner, kRimOuter, -0.01, kRimColour);
    addAnnulus(points, cells, colours, kRingInner, 1.0, 0.0, kRingColour);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(cells);
    poly->GetCellData()->SetScalars(colours);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUseCellData();
    ring->SetMapper(mapper);
    ring->GetProperty()->LightingOff();
    ring->SetCamera(renderer->GetActiveCamera());
    ring->PickableOff();
    ring->VisibilityOff();
    vtkTextProperty* text = label->GetTextProperty();
    text->SetColor(kRimColour[0] / 255.0, kRimColour[1] / 255.0, kRimColour[2] / 255.0);
    text->SetBackgroundColor(1.0, 1.0, 1.0);
    text->SetBackgroundOpacity(0.85);
    text->SetFrame(true);
    text->SetFrameColor(kRingColour[0] / 255.0, kRingColour[1] / 255.0, kRingColour[2] / 255.0);
    text->SetFrameWidth(2);
    text->BoldOn();
    text->SetVerticalJustificationToCentered();
    label->PickableOff();
    label->VisibilityOff();
    overlay->SetLayer(1);
    overlay->InteractiveOff();
    overlay->SetActiveCamera(renderer->GetActiveCamera());
    overlay->AddActor(ring);
    overlay->AddActor2D(label);
    vtkNew<vtkCallbackCommand> place;
    place->SetCallback(&Scene::Impl::placeLabel);
    place->SetClientData(this);
    overlay->AddObserver(vtkCommand::StartEvent, place);
}

void Scene::Impl::addRenderers(vtkRenderWindow* window) {
    window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
    window->AddRenderer(renderer);
    window->AddRenderer(overlay);
}

std::string Scene::Impl::shownName(int joint) const {
    const std::string& fileName = skeleton.joint(joint).name;
    const std::pair<core::Role, core::ClinicalJoint> clinical[] = {
        {core::Role::Hip, core::ClinicalJoint::Hip},           {core::Role::Knee, core::ClinicalJoint::Knee},
        {core::Role::Ankle, core::ClinicalJoint::Ankle},       {core::Role::Shoulder, core::ClinicalJoint::Shoulder},
        {core::Role::Elbow, core::ClinicalJoint::Elbow}};
    for (const auto& [role, clinicalJoint] : clinical)
        for (const core::Side side : core::kBothSides)
            if (roles.joint(role, side) == joint) {
                QString name = shownJointSide(clinicalJoint, side);
                if (!name.isEmpty()) name[0] = name[0].toUpper();
                return QStringLiteral("%1 (%2)").arg(name, QString::fromStdString(fileName)).toStdString();
            }
    return fileName;
}

void Scene::Impl::updateSelection() {
    if (!poses || selected < 0 || selected >= poses->jointCount()) {
        ring->VisibilityOff();
        label->VisibilityOff();
        return;
    }
    const glm::dvec3& p = poses->position(static_cast<std::size_t>(frame), selected);
    ring->SetPosition(p.x, p.y, p.z);
    ring->SetScale(kRingRadiusHeights * sizes.height);
    ring->VisibilityOn();
    const std::string name = shownName(selected);
    if (name != (label->GetInput() ? label->GetInput() : "")) {
        detail::setTextFont(label->GetTextProperty(), name, false);
        label->SetInput(name.c_str());
    }
    label->VisibilityOn();
}

}  // namespace kinema::ui
