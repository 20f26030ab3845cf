#pragma once
// Who and what a report is about: the patient and session fields the report dialog asks for (and the
// command line's --patient, --session-date, ...). Kept with the document while it is open; the clinician's
// name is also remembered in QSettings ("report/clinician") for the next patient.

#include <QString>

namespace kinema::ui {

struct ReportFields {
    QString patient;      ///< name or ID
    QString birth;        ///< date of birth or age, as typed
    QString sessionDate;  ///< as typed (ISO 8601 suggested); empty: the report says "not given"
    QString clinician;
    QString notes;        ///< the clinician's notes, several lines

    bool operator==(const ReportFields& o) const {
        return patient == o.patient && birth == o.birth && sessionDate == o.sessionDate &&
               clinician == o.clinician && notes == o.notes;
    }
};

}  // namespace kinema::ui
