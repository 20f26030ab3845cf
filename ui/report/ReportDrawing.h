#pragma once
// Inside the report: the drawing helpers its pages share (ReportPages.cpp, ReportGaitPages.cpp). Coordinates
// are points of the page.

#include <functional>
#include <vector>

#include <QColor>
#include <QFont>
#include <QString>
#include <QStringList>

#include "core/SegmentFrames.h"

class QPainter;
class QRectF;
class QWidget;

namespace kinema::ui::report {

struct Page;

inline const QColor kInk(0x20, 0x20, 0x20);
inline const QColor kMuted(0x60, 0x60, 0x60);
inline const QColor kRule(0xb0, 0xb0, 0xb0);
inline const QColor kEditedColour(0xd5, 0x5e, 0x00);  // Okabe-Ito vermilion, as "outside"

/// DejaVu Sans (or Sans Mono) at `points`.
QFont font(double points, bool bold = false, bool mono = false);
/// Draws `text` wrapped in `width` from `top`; returns the height used.
double paragraph(QPainter& p, double left, double top, double width, const QString& text, const QFont& f,
                 const QColor& colour = kInk);
/// A bold title, wrapped within `width`; returns the height used.
double heading(QPainter& p, double left, double top, double width, const QString& text, double points = 12.0);
/// A cell's look in table().
struct CellStyle {
    QColor background = Qt::transparent;
    QColor text = kInk;
    bool bold = false;
};
/// A table: `widths` in points, the header row bold on grey, each cell wrapped; `style(row, column)` may give
/// a cell its background and text colour. Returns the height used.
double table(QPainter& p, double left, double top, const std::vector<double>& widths, const QStringList& header,
             const std::vector<QStringList>& rows, const std::function<CellStyle(int, int)>& style = {},
             double points = 7.5);
/// Draws `widget` (a view of the document) into `area`, laid out at the area's size: the widget's pixels are
/// 1/logical-dpi inch (its fonts are sized in them), scaled to the page's points; a PDF painter keeps the
/// drawing as vectors. A light palette is used whatever the desktop's theme.
void drawView(QPainter& p, QWidget& widget, const QRectF& area);
/// The page's edits, one line each in the edited colour; returns the height used.
double paintEdits(QPainter& p, const Page& page, double left, double top, double width);
/// "1.25 s", "left", and a number with `decimals` ("–" for NaN, never "-0.0").
QString seconds(double s);
QString sideName(core::Side side);
QString number(double v, int decimals);

}  // namespace kinema::ui::report
