#include "articula/editing/undo_stack.hpp"

#include <atomic>
#include <stdexcept>
#include <utility>

namespace articula {

namespace {

// One counter for the whole process so that revisions of different stacks never collide.
std::uint64_t nextRevision() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

}  // namespace

// The commands pushed between beginGroup() and endGroup(), run as one step.
class UndoStack::Group final : public Command {
  public:
    explicit Group(std::string name) : name_(std::move(name)) {}

    std::string name() const override { return name_; }
    bool canRun(const PoseLibrary&, std::string*) const override { return true; }
    void apply(PoseLibrary& library) override {
        for (auto& c : children_) c->apply(library);
    }
    void revert(PoseLibrary& library) override {
        for (auto it = children_.rbegin(); it != children_.rend(); ++it) (*it)->revert(library);
    }

    // Appends an applied command, coalescing it into the previous one when that accepts it.
    void add(std::unique_ptr<Command> c) {
        if (!children_.empty() && children_.back()->mergeWith(*c)) return;
        children_.push_back(std::move(c));
    }
    bool empty() const { return children_.empty(); }

  private:
    std::string name_;
    std::vector<std::unique_ptr<Command>> children_;
};

UndoStack::UndoStack(std::size_t limit) : limit_(limit), revision_(nextRevision()) {}
UndoStack::UndoStack(UndoStack&&) noexcept = default;
UndoStack& UndoStack::operator=(UndoStack&&) noexcept = default;
UndoStack::~UndoStack() = default;

void UndoStack::touch() {
    revision_ = nextRevision();
}

bool UndoStack::push(PoseLibrary& library, std::unique_ptr<Command> command, std::string* whyNot) {
    if (!command) throw std::invalid_argument("UndoStack::push: null command");
    std::string reason;
    if (!command->canRun(library, &reason)) {
        if (reason.empty()) reason = command->name() + " cannot be done now.";
        if (whyNot) *whyNot = std::move(reason);
        return false;
    }
    command->apply(library);
    touch();
    if (group_)
        group_->add(std::move(command));
    else
        record(std::move(command));
    return true;
}

void UndoStack::record(std::unique_ptr<Command> step) {
    steps_.resize(position_);  // drop the redoable steps
    if (saved_ && *saved_ > position_) saved_.reset();
    steps_.push_back(std::move(step));
    ++position_;
    enforceLimit();
}

void UndoStack::enforceLimit() {
    if (limit_ == 0) return;
    while (steps_.size() > limit_) {
        if (position_ == 0) {  // only redoable steps left to drop (after setLimit)
            if (saved_ && *saved_ == steps_.size()) saved_.reset();
            steps_.pop_back();
            continue;
        }
        steps_.erase(steps_.begin());
        --position_;
        if (saved_) {
            if (*saved_ == 0)
                saved_.reset();
            else
                --*saved_;
        }
    }
}

bool UndoStack::canUndo() const {
    return !group_ && position_ > 0;
}
bool UndoStack::canRedo() const {
    return !group_ && position_ < steps_.size();
}

bool UndoStack::undo(PoseLibrary& library) {
    if (!canUndo()) return false;
    steps_[--position_]->revert(library);
    touch();
    return true;
}

bool UndoStack::redo(PoseLibrary& library) {
    if (!canRedo()) return false;
    steps_[position_++]->apply(library);
    touch();
    return true;
}

std::string UndoStack::undoName() const {
    return canUndo() ? steps_[position_ - 1]->name() : std::string();
}

std::string UndoStack::redoName() const {
    return canRedo() ? steps_[position_]->name() : std::string();
}

void UndoStack::beginGroup(std::string name) {
    if (group_)
        throw std::logic_error("UndoStack::beginGroup(\"" + name +
                               "\"): a group is already open (\"" + group_->name() + "\")");
    group_ = std::make_unique<Group>(std::move(name));
}

bool UndoStack::endGroup() {
    if (!group_) throw std::logic_error("UndoStack::endGroup: no group is open");
    std::unique_ptr<Group> g = std::move(group_);
    if (g->empty()) return false;
    record(std::move(g));
    return true;
}

void UndoStack::cancelGroup(PoseLibrary& library) {
    if (!group_) throw std::logic_error("UndoStack::cancelGroup: no group is open");
    std::unique_ptr<Group> g = std::move(group_);
    if (g->empty()) return;
    g->revert(library);
    touch();
}

void UndoStack::markSaved() {
    if (group_) throw std::logic_error("UndoStack::markSaved: a group is open");
    saved_ = position_;
}

bool UndoStack::isDirty() const {
    if (group_ && !group_->empty()) return true;
    return saved_ != position_;
}

void UndoStack::setLimit(std::size_t limit) {
    limit_ = limit;
    enforceLimit();
}

void UndoStack::clear() {
    if (group_) throw std::logic_error("UndoStack::clear: a group is open");
    const bool dirty = isDirty();
    steps_.clear();
    position_ = 0;
    saved_ = dirty ? std::nullopt : std::optional<std::size_t>(0);
}

}  // namespace articula
