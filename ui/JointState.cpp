#include "ui/JointState.h"

namespace kinema::ui {

QColor jointStateColor(JointState state) {
    switch (state) {
        case JointState::Within: return QColor(0x56, 0xB4, 0xE9);  // sky blue
        case JointState::Near: return QColor(0xE6, 0x9F, 0x00);    // orange
        case JointState::Beyond: return QColor(0xD5, 0x5E, 0x00);  // vermilion
        case JointState::NotAnalysed: break;
    }
    return QColor(0xB8, 0xB8, 0xB8);
}

QString jointStateMark(JointState state) {
    switch (state) {
        case JointState::Within: return QStringLiteral("ok");
        case JointState::Near: return QStringLiteral("~");
        case JointState::Beyond: return QStringLiteral("!!");
        case JointState::NotAnalysed: break;
    }
    return QString();
}

QString jointStateName(JointState state) {
    switch (state) {
        case JointState::Within: return QStringLiteral("within the norm");
        case JointState::Near: return QStringLiteral("at the limit (within tolerance)");
        case JointState::Beyond: return QStringLiteral("beyond the norm");
        case JointState::NotAnalysed: break;
    }
    return QStringLiteral("not analysed");
}

}  // namespace kinema::ui
