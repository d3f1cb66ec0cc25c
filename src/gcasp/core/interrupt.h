// A request to stop, as SIGINT or SIGTERM make it: the commands' loops ask
// between units of work (a frame, a scene) and stop there, so that what is
// written stays complete and a rerun resumes. Only apps/ installs the
// signal handlers; library code only asks.
#pragma once

namespace gcasp {

// Records that signal `signal_number` asked to stop. Async-signal-safe.
void RequestStop(int signal_number);

// The signal that asked to stop, or 0 when none did.
int StopSignal();

// Forgets a request (for tests).
void ClearStopRequest();

}  // namespace gcasp
