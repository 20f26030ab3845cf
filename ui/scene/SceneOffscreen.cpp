// Scene: drawing into images offscreen (Scene.h, renderOffscreen), larger than full HD in tiles.
#include "ui/scene/Scene.h"

#include "ui/scene/SceneImpl.h"

namespace kinema::ui {

bool Scene::canRender() { return !qEnvironmentVariableIsEmpty("DISPLAY"); }

QImage Scene::Impl::grabWindow() {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(ownWindow);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkImageData* img = grab->GetOutput();
    int dims[3];
    img->GetDimensions(dims);
    QImage out(dims[0], dims[1], QImage::Format_RGB888);
    const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
    for (int row = 0; row < dims[1]; ++row)
        std::copy_n(src + static_cast<std::size_t>(row) * dims[0] * 3, dims[0] * 3, out.scanLine(dims[1] - 1 - row));
    return out;
}

QImage Scene::Impl::renderTiles(int width, int height, int tiles) {
    // Each tile is the part of the whole image it covers (the camera's view angle narrowed, its window centre
    // moved), drawn with a guard band wider than the largest point sprite: a point whose centre lies outside a
    // window is not drawn at all, and would be cut at the tile's edge.
    const int tileWidth = (width + tiles - 1) / tiles, tileHeight = (height + tiles - 1) / tiles;
    const int guard = static_cast<int>(std::ceil(6.0 * pixelScale)) + 4;
    const int windowWidth = tileWidth + 2 * guard, windowHeight = tileHeight + 2 * guard;
    ownWindow->SetSize(windowWidth, windowHeight);
    vtkCamera* cam = renderer->GetActiveCamera();
    const double viewAngle = cam->GetViewAngle();
    double centre[2];
    cam->GetWindowCenter(centre);
    const double halfTan = std::tan(glm::radians(viewAngle / 2.0));
    cam->SetViewAngle(2.0 * glm::degrees(std::atan(halfTan * windowHeight / height)));
    // The caption at its place in the whole image, in each tile's pixels.
    vtkCoordinate* captionAt = caption->GetPositionCoordinate();
    const int captionSystem = captionAt->GetCoordinateSystem();
    double captionPosition[3];
    captionAt->GetValue(captionPosition);
    captionAt->SetCoordinateSystemToDisplay();
    QImage out(width, height, QImage::Format_RGB888);
    for (int ty = 0; ty < tiles; ++ty)
        for (int tx = 0; tx < tiles; ++tx) {
            const int x0 = tx * tileWidth, y0 = ty * tileHeight;  // lower-left pixel of the tile, y up
            if (x0 >= width || y0 >= height) continue;
            cam->SetWindowCenter((centre[0] * width + 2.0 * x0 + tileWidth - width) / windowWidth,
                                 (centre[1] * height + 2.0 * y0 + tileHeight - height) / windowHeight);
            caption->SetPosition(captionPosition[0] * width - (x0 - guard), captionPosition[1] * height - (y0 - guard));
            ownWindow->Render();
            const QImage tile = grabWindow();
            const int columns = std::min(tileWidth, width - x0), rows = std::min(tileHeight, height - y0);
            for (int r = 0; r < rows; ++r) {
                const uchar* from = tile.constScanLine(windowHeight - 1 - (guard + r)) + guard * 3;
                std::copy_n(from, columns * 3, out.scanLine(height - 1 - (y0 + r)) + x0 * 3);
            }
        }
    cam->SetViewAngle(viewAngle);
    cam->SetWindowCenter(centre[0], centre[1]);
    captionAt->SetCoordinateSystem(captionSystem);
    caption->SetPosition(captionPosition[0], captionPosition[1]);
    return out;
}

QImage Scene::renderOffscreen(int width, int height) {
    Impl& d = *m_impl;
    if (!d.ownWindow) {
        d.ownWindow = vtkSmartPointer<vtkRenderWindow>::New();
        d.ownWindow->SetOffScreenRendering(1);
        d.ownWindow->SetMultiSamples(0);
        if (d.window) {
            d.window->RemoveRenderer(d.renderer);
            d.window->RemoveRenderer(d.overlay);
        }
        d.addRenderers(d.ownWindow);
        d.window = d.ownWindow;
    }
    d.renderer->ResetCameraClippingRange();
    // Beyond full HD the image is drawn in tiles by a window of about 1920x1080: a new window's buffers are
    // allocated (and page-faulted) at its size, which was most of the first 3840x2160 image on llvmpipe
    // (ExportBench: 1.08 s, 0.5 s in tiles).
    const int tiles = std::max({1, (width + 1919) / 1920, (height + 1079) / 1080});
    if (tiles > 1) return d.renderTiles(width, height, tiles);
    d.ownWindow->SetSize(width, height);
    d.ownWindow->Render();
    return d.grabWindow();
}

}  // namespace kinema::ui
