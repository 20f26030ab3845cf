// Under AddressSanitizer: keeps Mesa's software driver loaded until the process ends, so that
// LeakSanitizer's report at exit names it. Mesa unloads the driver when Qt closes the X display; what the
// driver still held (its own globals pointed to it) is then reported with addresses that belong to
// whatever library was mapped there since (libQt5Gui, libubsan, ...), which no suppression can name.
// With the driver kept, tests/lsan.supp suppresses it by its name and every other leak is still reported.

#if defined(__SANITIZE_ADDRESS__)

#include <dlfcn.h>

namespace {

[[maybe_unused]] void* const kMesaDriver =
    dlopen("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", RTLD_LAZY | RTLD_NODELETE);  // null elsewhere: fine

}  // namespace

#endif
