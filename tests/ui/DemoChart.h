#pragma once
// The chart tests' document: the normal demo (a gait baked from a curve set, its set kept), analysed
// against the default norm set, in a shown 1200x700 chart.

#include "UiTestSupport.h"
#include "ui/chart/ChartView.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"

namespace kinema::test {

struct DemoChart {
    ui::Document doc;
    ui::ViewState view{&doc};
    ui::AnalysisUpdater updater{&doc};
    ui::ChartView chart{&doc, &view};
    DemoChart() {
        view.setNormSet(ui::defaultNormSet());
        updater.setNormSet(ui::defaultNormSet());
        doc.setContent(demoContent());
        chart.resize(1200, 700);
        chart.show();
    }
    /// Waits for the analysis of the current motion.
    bool analysisCurrent() {
        return waitUntil([&] { return doc.analysisIsCurrent() && !updater.isBusy(); });
    }
    double cycle() const { return doc.gaitCycleSeconds(); }
    double dt() const { return doc.frameTimeSeconds(); }
};

}  // namespace kinema::test
