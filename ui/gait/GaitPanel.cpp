#include "ui/gait/GaitPanel.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/GaitAnalysis.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewStyle.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

namespace {

QString number(double v, int decimals) {
    if (!std::isfinite(v)) return QStringLiteral("–");
    return localNumber(v, decimals);
}

int decimalsFor(const std::string& unit) {
    if (unit == "m" || unit == "s" || unit == "m/s") return 2;
    return 1;
}


}  // namespace

GaitPanel::GaitPanel(GaitModel* model, QWidget* parent)
    : QWidget(parent),
      m_model(model),
      m_summary(new QLabel(this)),
      m_band(new QComboBox(this)),
      m_parameters(new QTableWidget(this)),
      m_map(new MapChart(model, this)) {
    setObjectName(QStringLiteral("gaitPanel"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setObjectName(QStringLiteral("gaitSummary"));
    m_band->setObjectName(QStringLiteral("gaitBand"));
    m_band->setToolTip(tr("The normative band the scores and the cycle view compare with: by default the band "
                          "of the set whose walking speed is nearest to the patient's"));
    m_parameters->setObjectName(QStringLiteral("gaitParameters"));
    m_parameters->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_parameters->verticalHeader()->hide();
    m_parameters->horizontalHeader()->setStretchLastSection(true);
    m_parameters->setAlternatingRowColors(true);

    auto* bandRow = new QHBoxLayout;
    bandRow->addWidget(new QLabel(tr("Normal band:"), this));
    bandRow->addWidget(m_band, 1);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(m_parameters);
    splitter->addWidget(m_map);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(m_summary);
    layout->addLayout(bandRow);
    layout->addWidget(splitter, 1);

    connect(m_band, qOverload<int>(&QComboBox::activated), this, [this](int index) {
        const QString id = m_band->itemData(index).toString();
        m_model->setBandChoice(id.isEmpty() ? std::nullopt : std::optional<std::string>(id.toStdString()));
    });
    connect(model, &GaitModel::analysisChanged, this, &GaitPanel::refresh);
    connect(model, &GaitModel::comparisonChanged, this, &GaitPanel::refresh);
    connect(model, &GaitModel::busyChanged, this, &GaitPanel::refresh);
    connect(model, &GaitModel::eventsChanged, this, &GaitPanel::refresh);
    fillBands();
    refresh();
}

void GaitPanel::fillBands() {
    m_band->clear();
    m_band->addItem(tr("By walking speed (automatic)"), QString());
    if (const auto bands = m_model->bands())
        for (const core::GaitBand& b : bands->bands) m_band->addItem(vocabulary(b.name), QString::fromStdString(b.id));
}

void GaitPanel::refresh() {
    const auto a = m_model->analysis();
    const auto other = m_model->comparison();
    m_map->update();
    if (!a) {
        m_summary->setText(m_model->isBusy() ? tr("Finding the gait cycles…") : tr("No gait analysis."));
        m_parameters->clear();
        m_parameters->setRowCount(0);
        return;
    }
    QStringList lines;
    lines << tr("<b>%1</b>: %2 (%3 left, %4 right); events %5.")
                 .arg(vocabulary(core::toString(a->detection.locomotion)).toHtmlEscaped())
                 .arg(tr("%n cycle(s)", "", static_cast<int>(a->cycles.size())))
                 .arg(a->cycleCount(core::Side::Left))
                 .arg(a->cycleCount(core::Side::Right))
                 .arg(m_model->eventsSource().toHtmlEscaped());
    for (const core::GaitSpan& s : a->detection.excluded)
        lines << tr("Left out: frames %1–%2, %3.").arg(s.first + 1).arg(s.last > s.first ? s.last : s.first + 1).arg(vocabulary(s.reason).toHtmlEscaped());
    lines << QString::fromStdString(a->scaling).toHtmlEscaped();
    if (a->band)
        lines << tr("Band: %1, %2.").arg(vocabulary(a->band->name).toHtmlEscaped(), QString::fromStdString(a->bandChoice).toHtmlEscaped());
    for (const std::string& m : a->messages) lines << QStringLiteral("<i>%1</i>").arg(QString::fromStdString(m).toHtmlEscaped());
    if (!m_model->lastSaveError().isEmpty()) lines << QStringLiteral("<i>%1</i>").arg(m_model->lastSaveError().toHtmlEscaped());
    if (other) lines << tr("Compared with %1 (its values in the last columns; change = this minus that).").arg(m_model->comparisonName().toHtmlEscaped());
    m_summary->setText(lines.join(QStringLiteral("<br>")));

    QStringList headers{tr("Parameter"), tr("Unit"), tr("Left"), tr("Right"), tr("Both"), tr("Symmetry %")};
    if (other) headers << tr("Other: both") << tr("Change");
    m_parameters->clear();
    m_parameters->setColumnCount(headers.size());
    m_parameters->setHorizontalHeaderLabels(headers);
    std::vector<std::vector<QString>> rows;
    std::vector<bool> flagged;
    for (const core::GaitParameter& p : a->parameters) {
        const int d = decimalsFor(p.unit);
        std::vector<QString> row{vocabulary(p.label), vocabulary(p.unit), number(p.left, d),
                                 number(p.right, d), number(p.both, d), number(p.symmetryIndexPct(), 1)};
        if (other) {
            const core::GaitParameter* o = other->parameter(p.id);
            row.push_back(o ? number(o->both, d) : QStringLiteral("–"));
            row.push_back(o ? number(p.both - o->both, d) : QStringLiteral("–"));
        }
        rows.push_back(row);
        flagged.push_back(false);
    }
    if (a->band && !a->scores.refused && a->hasCycles()) {
        auto scoreRow = [&](const QString& name, double left, double right, double both, double otherValue) {
            std::vector<QString> row{name, QStringLiteral("°"), number(left, 1), number(right, 1), number(both, 1),
                                     QString()};
            bool beyond = false;
            if (other) {
                row.push_back(number(otherValue, 1));
                const double change = both - otherValue;
                beyond = std::isfinite(change) && std::abs(change) > core::kGpsMcidDeg;
                row.push_back(number(change, 1) + (beyond ? QStringLiteral(" *") : QString()));
            }
            rows.push_back(row);
            flagged.push_back(beyond);
        };
        const bool otherScores = other && other->band && !other->scores.refused && other->hasCycles();
        scoreRow(tr("Gait Profile Score"), a->scores.sides[0].meanGps, a->scores.sides[1].meanGps, a->scores.overallGps,
                 otherScores ? other->scores.overallGps : NAN);
        for (std::size_t i = 0; i < core::kGpsVariables.size(); ++i) {
            const double l = a->scores.sides[0].meanGvs[i], r = a->scores.sides[1].meanGvs[i];
            const double otherBoth = otherScores
                                         ? std::sqrt(0.5 * (other->scores.sides[0].meanGvs[i] * other->scores.sides[0].meanGvs[i] +
                                                            other->scores.sides[1].meanGvs[i] * other->scores.sides[1].meanGvs[i]))
                                         : NAN;
            scoreRow(tr("GVS %1").arg(shownGaitVariable(core::kGpsVariables[i])), l, r,
                     std::sqrt(0.5 * (l * l + r * r)), otherBoth);
        }
    }
    m_parameters->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < static_cast<int>(rows.size()); ++r)
        for (int c = 0; c < static_cast<int>(rows[r].size()); ++c) {
            auto* item = new QTableWidgetItem(rows[r][c]);
            if (c >= 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            if (flagged[r] && c == static_cast<int>(rows[r].size()) - 1) {
                item->setBackground(QColor(0xFF, 0xE0, 0xB0));
                item->setToolTip(tr("The change is beyond the minimal clinically important difference (%1°)")
                                     .arg(core::kGpsMcidDeg));
            }
            m_parameters->setItem(r, c, item);
        }
    m_parameters->resizeColumnsToContents();
}

MapChart::MapChart(GaitModel* model, QWidget* parent) : QWidget(parent), m_model(model) {
    setObjectName(QStringLiteral("gaitMap"));
    setToolTip(tr("Movement Analysis Profile (Baker 2009): each variable's Gait Variable Score, the RMS "
                  "difference from the band's mean over the cycle; the Gait Profile Score last. The dashed line "
                  "is the minimal clinically important difference of the GPS (1.6°)."));
}

void MapChart::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    const auto a = m_model->analysis();
    const QFontMetricsF fm(font());
    if (!a || !a->band || a->scores.refused || !a->hasCycles()) {
        p.setPen(QColor(0x40, 0x40, 0x40));
        const QString why = a && a->scores.refused ? QString::fromStdString(*a->scores.refused)
                                                    : tr("No scores: no gait cycles or no band.");
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, why);
        return;
    }
    const auto other = m_model->comparison();
    const bool otherScores = other && other->band && !other->scores.refused && other->hasCycles();
    const int groups = static_cast<int>(core::kGpsVariables.size()) + 1;  // + GPS
    const QRectF plot = QRectF(rect()).adjusted(fm.horizontalAdvance(QStringLiteral("30°")) + 10.0, fm.height() * 1.5,
                                                -8.0, -fm.height() * 3.2);
    double top = core::kGpsMcidDeg * 2.0;
    auto value = [&](const core::GaitAnalysis& g, int group, std::size_t side) {
        return group < groups - 1 ? g.scores.sides[side].meanGvs[static_cast<std::size_t>(group)]
                                  : g.scores.sides[side].meanGps;
    };
    for (int g = 0; g < groups; ++g)
        for (std::size_t s = 0; s < 2; ++s) {
            const double v = value(*a, g, s);
            if (std::isfinite(v)) top = std::max(top, v);
            if (otherScores && std::isfinite(value(*other, g, s))) top = std::max(top, value(*other, g, s));
        }
    const double step = niceStep(top, 4.0);
    top = std::ceil(top / step) * step;
    auto y = [&](double v) { return plot.bottom() - plot.height() * v / top; };
    p.setPen(QColor(0x30, 0x30, 0x30));
    p.drawText(QRectF(plot.left(), 0, plot.width(), fm.height() * 1.4), Qt::AlignLeft | Qt::AlignVCenter,
               tr("Movement Analysis Profile, GVS (°) — GPS %1°").arg(number(a->scores.overallGps, 1)));
    for (double t = 0.0; t <= top + 1e-9; t += step) {
        p.setPen(QColor(0xE0, 0xE0, 0xE0));
        p.drawLine(QPointF(plot.left(), y(t)), QPointF(plot.right(), y(t)));
        p.setPen(QColor(0x50, 0x50, 0x50));
        p.drawText(QRectF(0, y(t) - fm.height() / 2, plot.left() - 4.0, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(t));
    }
    const double groupWidth = plot.width() / groups;
    const double bar = groupWidth * (otherScores ? 0.2 : 0.34);
    for (int g = 0; g < groups; ++g) {
        const double gx = plot.left() + g * groupWidth + groupWidth * 0.1;
        for (std::size_t s = 0; s < 2; ++s) {
            const core::Side side = s == 0 ? core::Side::Left : core::Side::Right;
            const double v = value(*a, g, s);
            const double bx = gx + s * bar * (otherScores ? 2.0 : 1.0);
            if (std::isfinite(v)) {
                QBrush brush(sideColour(side), side == core::Side::Left ? Qt::SolidPattern : Qt::BDiagPattern);
                p.setPen(QPen(sideColour(side), 1.0));
                p.setBrush(brush);
                p.drawRect(QRectF(bx, y(v), bar, plot.bottom() - y(v)));
            }
            if (otherScores && std::isfinite(value(*other, g, s))) {
                const double ov = value(*other, g, s);
                p.setBrush(Qt::NoBrush);
                p.setPen(QPen(sideColour(side).darker(140), 1.4, Qt::DotLine));
                p.drawRect(QRectF(bx + bar, y(ov), bar, plot.bottom() - y(ov)));
            }
        }
        const QString name = g < groups - 1 ? shownGaitVariable(core::kGpsVariables[static_cast<std::size_t>(g)])
                                            : tr("GPS");
        p.setPen(QColor(0x30, 0x30, 0x30));
        p.save();
        p.translate(plot.left() + (g + 0.5) * groupWidth, plot.bottom() + 4.0);
        p.drawText(QRectF(-groupWidth / 2, 0, groupWidth, fm.height() * 2.8), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
                   name);
        p.restore();
    }
    QPen mcid(QColor(0x60, 0x60, 0x60), 1.0, Qt::DashLine);
    p.setPen(mcid);
    p.drawLine(QPointF(plot.left(), y(core::kGpsMcidDeg)), QPointF(plot.right(), y(core::kGpsMcidDeg)));
    p.setPen(QColor(0xB0, 0xB0, 0xB0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
}

}  // namespace kinema::ui
