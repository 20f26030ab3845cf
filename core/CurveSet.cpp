#include "core/CurveSet.h"

#include <algorithm>
#include <cmath>

#include "core/CurveEdit.h"
#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {

namespace {

bool sameKey(const CurveEntry& e, const std::string& joint, const std::string& side, const std::string& dof) {
    return e.joint == joint && e.side == side && e.dof == dof;
}

}  // namespace

const CurveEntry* CurveSet::find(const std::string& joint, const std::string& side,
                                 const std::string& dof) const {
    for (const CurveEntry& e : m_curves) {
        if (sameKey(e, joint, side, dof)) return &e;
    }
    if (side == "left" || side == "right") {
        for (const CurveEntry& e : m_curves) {
            if (sameKey(e, joint, kSideBoth, dof)) return &e;
        }
    }
    return nullptr;
}

void CurveSet::set(CurveEntry entry) {
    if (entry.curve.timeBase() != m_timeBase) {
        throw Error(
            core::format(core::translate("kinema::core::CurveSet",
                                         "curve set: curve %1/%2/%3 has a different time base than the set"),
                         {entry.joint, entry.side, entry.dof}));
    }
    for (CurveEntry& e : m_curves) {
        if (sameKey(e, entry.joint, entry.side, entry.dof)) {
            e = std::move(entry);
            return;
        }
    }
    m_curves.push_back(std::move(entry));
}

bool CurveSet::remove(const std::string& joint, const std::string& side, const std::string& dof) {
    const auto it = std::find_if(m_curves.begin(), m_curves.end(),
                                 [&](const CurveEntry& e) { return sameKey(e, joint, side, dof); });
    if (it == m_curves.end()) return false;
    m_curves.erase(it);
    return true;
}

CurveSet CurveSet::expandBothSides(double rightPhaseShift) const {
    CurveSet out = *this;
    out.m_curves.clear();
    for (const CurveEntry& e : m_curves) {
        if (e.side != kSideBoth) {
            out.m_curves.push_back(e);
            continue;
        }
        CurveEntry left = e;
        left.side = "left";
        CurveEntry right = e;
        right.side = "right";
        if (rightPhaseShift != 0.0) right.curve = copyLeftToRight(e.curve, rightPhaseShift);
        out.m_curves.push_back(std::move(left));
        out.m_curves.push_back(std::move(right));
    }
    return out;
}

bool CurveSet::hasSharedSides() const {
    return std::any_of(m_curves.begin(), m_curves.end(),
                       [](const CurveEntry& e) { return e.side == kSideBoth; });
}

double CurveSet::lockedRightCursor(double left) {
    double r = std::fmod(left + 0.5 * kCyclePercent, kCyclePercent);
    if (r < 0.0) r += kCyclePercent;
    return r;
}

std::vector<std::string> paperJointRoles() {
    return {"hip", "knee", "ankle", "shoulder", "elbow"};
}

}  // namespace kinema::core
