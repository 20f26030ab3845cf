#include "ui/BackgroundPriority.h"

#include <sys/resource.h>
#include <unistd.h>

namespace kinema::ui {

void runAtBackgroundPriority() {
    constexpr int kBackgroundNice = 10;
    // On Linux the nice value belongs to the thread whose id is given (here: the calling one).
    const auto self = static_cast<id_t>(::gettid());
    if (::getpriority(PRIO_PROCESS, self) < kBackgroundNice) ::setpriority(PRIO_PROCESS, self, kBackgroundNice);
}

}  // namespace kinema::ui
