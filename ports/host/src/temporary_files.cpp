#include "quadgrasp/host/temporary_files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <initializer_list>

namespace quadgrasp::host {
namespace {

constexpr int kSlots = 8;
constexpr std::size_t kNameCapacity = 64;

struct Slot {
  volatile std::sig_atomic_t used = 0;
  int folder_fd = -1;
  char name[kNameCapacity] = {};
};

Slot g_slots[kSlots];

extern "C" void remove_and_reraise(int signal_number) {
  for (Slot& slot : g_slots)
    if (slot.used) ::unlinkat(slot.folder_fd, slot.name, 0);
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  ::sigaction(signal_number, &fallback, nullptr);
  ::raise(signal_number);
}

}  // namespace

void remove_temporaries_on_signal() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction current {};
    ::sigaction(signal_number, nullptr, &current);
    if (current.sa_handler == SIG_IGN) continue;
    struct sigaction handler {};
    handler.sa_handler = remove_and_reraise;
    sigfillset(&handler.sa_mask);  // one cleanup at a time
    ::sigaction(signal_number, &handler, nullptr);
  }
}

bool register_temporary(int folder_fd, const char* name, int& slot) {
  if (std::strlen(name) >= kNameCapacity) return false;
  for (int i = 0; i < kSlots; ++i) {
    if (g_slots[i].used) continue;
    g_slots[i].folder_fd = folder_fd;
    std::strcpy(g_slots[i].name, name);
    g_slots[i].used = 1;  // last: the handler sees a slot only once it is complete
    slot = i;
    return true;
  }
  return false;
}

void forget_temporary(int slot) {
  if (slot >= 0 && slot < kSlots) g_slots[slot].used = 0;
}

}  // namespace quadgrasp::host
