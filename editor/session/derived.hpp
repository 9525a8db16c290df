#pragma once
// Data the editor derives from the document and the view (the pose field, the displayed net,
// the heat map, the curves, occlusion, the control points seen): each is recomputed only when
// its key changes. The key is everything the data depends on, as a value: a tuple of revision
// numbers, selections, sizes. Nothing is keyed by a sentinel or a formatted string, and
// forgetting a dependency is a visible omission in the key's type.
#include <optional>
#include <tuple>
#include <utility>

namespace articula::editor {

// What a derived value was last computed for: update(key) says whether it must be computed
// again (the key differs, or nothing was computed since reset()).
template <typename Key>
class DerivedKey {
  public:
    // True (and remembers key) when key differs from the last one.
    bool update(const Key& key) {
        if (set_ && key_ == key) return false;
        key_ = key;
        set_ = true;
        return true;
    }
    bool current(const Key& key) const { return set_ && key_ == key; }
    bool empty() const { return !set_; }  // nothing computed (since reset())
    void reset() { set_ = false; }

  private:
    // Not std::optional<Key>: GCC 12 sees a maybe-uninitialized tuple through it.
    Key key_{};
    bool set_ = false;
};

// A value of type T derived for a Key: get(key, compute) returns the value computed for that
// key, calling compute() (which returns a T) only when the key changed. A compute that throws
// leaves nothing computed (the next get tries again).
template <typename T, typename... Key>
class Derived {
  public:
    using KeyType = std::tuple<Key...>;

    template <typename Compute>
    const T& get(const KeyType& key, Compute&& compute) {
        if (!value_ || !key_.current(key)) {
            key_.reset();
            value_.reset();
            value_.emplace(std::forward<Compute>(compute)());
            key_.update(key);
        }
        return *value_;
    }
    // The value last computed (null when none, or after reset()).
    const T* value() const { return value_ ? &*value_ : nullptr; }
    T* value() { return value_ ? &*value_ : nullptr; }
    bool current(const KeyType& key) const { return value_ && key_.current(key); }
    void reset() {
        key_.reset();
        value_.reset();
    }

  private:
    DerivedKey<KeyType> key_;
    std::optional<T> value_;
};

}  // namespace articula::editor
