#pragma once
// Background jobs (loading, analysis) run at a lower scheduling priority (nice 10), so that the UI thread
// and the software renderer's threads get a core the moment they wake. On 2 cores with llvmpipe, a job at
// normal priority made a render wait 50-90 ms for its turn (RenderBench, BM_LongestUiStallWhileOpening);
// the job only loses the time the UI actually uses, and still gets a tenth of a busy machine.

namespace kinema::ui {

/// Lowers the calling thread's priority to nice 10; threads it starts inherit it. Idempotent (never
/// raises it back); failures are ignored (the job then runs at normal priority).
void runAtBackgroundPriority();

}  // namespace kinema::ui
