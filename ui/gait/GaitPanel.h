#pragma once
// The Gait panel: what the gait analysis found (walking or not, cycles per side, where the events come from,
// the body height used for the lengths, the band and why), the spatio-temporal parameters per side with the
// left/right symmetry index, and the Movement Analysis Profile: the Gait Variable Score of every GPS
// variable per side as bars, with the Gait Profile Score (Baker 2009). With a second session compared,
// its values stand beside, differences beyond the MCID marked.

#include <QWidget>

class QComboBox;
class QLabel;
class QTableWidget;

namespace kinema::ui {

class GaitModel;
class MapChart;

class GaitPanel : public QWidget {
    Q_OBJECT
public:
    explicit GaitPanel(GaitModel* model, QWidget* parent = nullptr);

    QLabel* summaryLabel() const { return m_summary; }
    QTableWidget* parameterTable() const { return m_parameters; }
    QComboBox* bandCombo() const { return m_band; }
    MapChart* mapChart() const { return m_map; }

private:
    void refresh();
    void fillBands();

    GaitModel* m_model;
    QLabel* m_summary;
    QComboBox* m_band;
    QTableWidget* m_parameters;
    MapChart* m_map;
};

/// The Movement Analysis Profile: a bar per GPS variable and side (left red, right blue hatched), the GPS
/// bars last, a line at the MCID; a compared session's bars drawn as outlines beside.
class MapChart : public QWidget {
    Q_OBJECT
public:
    explicit MapChart(GaitModel* model, QWidget* parent = nullptr);
    QSize sizeHint() const override { return {520, 220}; }
    QSize minimumSizeHint() const override { return {300, 160}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    GaitModel* m_model;
};

}  // namespace kinema::ui
