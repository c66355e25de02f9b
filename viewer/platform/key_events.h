#pragma once
// Key events between two frames, handed on a frame at a time to a reader that samples key state
// once a frame. Dear ImGui 1.86 reads io.KeysDown[] at NewFrame, so a key pressed and released
// between two frames would never be seen down there. Here each key changes state at most once a
// frame; a later change of the same key waits for the next frame, so a tap reads as down for one
// frame, then up. A modifier (Shift, Ctrl, Alt, Super) released in the frame a key is pressed
// waits for the next frame too, so a shortcut such as Ctrl+A reads with Ctrl down. Fixed
// storage, no allocation; events beyond the capacity are dropped.

namespace tdbn::viewer {

// One key event, as GLFW reports it (action: 0 release, 1 press, 2 repeat).
struct KeyEvent {
    int key = 0, scancode = 0, action = 0, mods = 0;
};

class KeyEventQueue {
  public:
    static constexpr int kCapacity = 64;
    static constexpr int kRepeat = 2;  // an action that leaves the key's state as it is
    static constexpr int kPress = 1, kRelease = 0;
    // GLFW's codes of the modifier keys: left and right Shift, Ctrl, Alt, Super.
    static constexpr int kFirstModifier = 340, kLastModifier = 347;

    // From the key callback. False when the queue is full (the event is dropped).
    bool push(const KeyEvent& event);
    // Hands this frame's events to `deliver(const KeyEvent&)` in order: for each key, the events
    // up to and including its first press or release; the rest stay queued for the next frame.
    template <class Deliver>
    void release_frame(Deliver&& deliver);
    int pending() const { return count_; }

  private:
    KeyEvent events_[kCapacity];
    int count_ = 0;
};

template <class Deliver>
void KeyEventQueue::release_frame(Deliver&& deliver) {
    int changed[kCapacity];  // keys that changed state this frame, or have an event held back
    int changed_count = 0, kept = 0;
    bool pressed = false;  // a key went down this frame
    for (int i = 0; i < count_; ++i) {
        const KeyEvent e = events_[i];
        bool held =
            pressed && e.action == kRelease && e.key >= kFirstModifier && e.key <= kLastModifier;
        for (int k = 0; k < changed_count && !held; ++k) held = changed[k] == e.key;
        if (held) {
            if (changed_count < kCapacity)
                changed[changed_count++] = e.key;  // its later events wait
            events_[kept++] = e;  // keeps its order behind the change already delivered
            continue;
        }
        deliver(e);
        pressed = pressed || e.action == kPress;
        if (e.action != kRepeat && changed_count < kCapacity) changed[changed_count++] = e.key;
    }
    count_ = kept;
}

}  // namespace tdbn::viewer
