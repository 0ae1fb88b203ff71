#pragma once

// Ending a process that left a thread behind. A TorchScript forward that runs past its limit keeps
// running in its own thread (it cannot be stopped from outside); a normal exit would then run the
// static destructors of the very libraries that thread is still inside, and may crash the process
// after its work is done and recorded. A process that abandoned a thread ends without them.

namespace rose::core {

// Called by whoever leaves a thread running that may outlive main().
void note_abandoned_thread();

bool has_abandoned_threads();

// Returns `exit_code` when no thread was abandoned. Otherwise flushes stdout and stderr and ends
// the process at once with `exit_code` (std::_Exit: no static destructors, no atexit handlers).
int finish_process(int exit_code);

}  // namespace rose::core
