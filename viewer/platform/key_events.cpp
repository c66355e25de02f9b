#include "platform/key_events.h"

namespace tdbn::viewer {

bool KeyEventQueue::push(const KeyEvent& event) {
    if (count_ == kCapacity) return false;
    events_[count_++] = event;
    return true;
}

}  // namespace tdbn::viewer
