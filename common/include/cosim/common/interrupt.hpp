// SIGINT/SIGTERM handling shared by the launcher and the participants: the
// handler only sets a flag; loops poll interrupted() and stop cleanly, so
// records are flushed and the peer is told why.
#pragma once

namespace cosim {

void install_interrupt_handlers();
bool interrupted();
int interrupt_signal();  // the signal that set the flag, or 0

}  // namespace cosim
