#include "ui/document/RangeStateStyle.h"

#include <QCoreApplication>

namespace kinema::ui {

QColor rangeStateColor(RangeState state) {
    switch (state) {
        case RangeState::Within: return QColor(0x56, 0xB4, 0xE9);  // sky blue
        case RangeState::Borderline: return QColor(0xE6, 0x9F, 0x00);    // orange
        case RangeState::Outside: return QColor(0xD5, 0x5E, 0x00);  // vermilion
        case RangeState::NotAnalysed: break;
    }
    return QColor(0xB8, 0xB8, 0xB8);
}

QString rangeStateMark(RangeState state) {
    switch (state) {
        case RangeState::Within: return QCoreApplication::translate("kinema::ui::RangeStateStyle", "ok");
        case RangeState::Borderline: return QStringLiteral("~");
        case RangeState::Outside: return QStringLiteral("!!");
        case RangeState::NotAnalysed: break;
    }
    return QString();
}

QString rangeStateName(RangeState state) {
    switch (state) {
        case RangeState::Within: return QCoreApplication::translate("kinema::ui::RangeStateStyle", "within the norm");
        case RangeState::Borderline: return QCoreApplication::translate("kinema::ui::RangeStateStyle", "borderline (outside by at most the margin)");
        case RangeState::Outside: return QCoreApplication::translate("kinema::ui::RangeStateStyle", "outside the norm");
        case RangeState::NotAnalysed: break;
    }
    return QCoreApplication::translate("kinema::ui::RangeStateStyle", "not analysed");
}

}  // namespace kinema::ui
