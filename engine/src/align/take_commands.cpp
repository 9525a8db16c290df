#include "articula/align/take_commands.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace articula {
namespace {

// Commands that replace the alignment and corrections keep the previous ones for revert();
// a take is small (a few thousand phonemes), so a copy is simpler than a diff and exact.
class SnapshotCommand : public TakeCommand {
  public:
    void revert(Take& take) override {
        take.alignment = std::move(beforeAlignment_);
        take.corrections = std::move(beforeCorrections_);
    }

  protected:
    void remember(const Take& take) {
        beforeAlignment_ = take.alignment;
        beforeCorrections_ = take.corrections;
    }

  private:
    std::optional<Alignment> beforeAlignment_;
    std::vector<BoundaryCorrection> beforeCorrections_;
};

class MoveBoundary final : public SnapshotCommand {
  public:
    MoveBoundary(std::size_t phoneme, BoundaryCorrection::Edge edge, double time)
        : phoneme_(phoneme), edge_(edge), time_(time) {}
    std::string name() const override {
        return std::string("Move ") + (edge_ == BoundaryCorrection::Edge::Start ? "start" : "end") +
               " of phoneme " + std::to_string(phoneme_);
    }
    bool canRun(const Take& take, std::string* whyNot) const override {
        if (!take.alignment) return fail(whyNot, "The take is not aligned yet.");
        if (phoneme_ >= take.alignment->phonemes.size())
            return fail(whyNot, "The take has no phoneme " + std::to_string(phoneme_) + ".");
        if (!std::isfinite(time_)) return fail(whyNot, "The time is not a number.");
        return true;
    }
    void apply(Take& take) override {
        remember(take);
        const double used = moveBoundary(*take.alignment, phoneme_, edge_, time_);
        auto& c = take.corrections;
        c.erase(std::remove_if(c.begin(), c.end(),
                               [&](const BoundaryCorrection& x) {
                                   return x.phoneme == phoneme_ && x.edge == edge_;
                               }),
                c.end());
        c.push_back({phoneme_, edge_, used});
        std::sort(c.begin(), c.end(), [](const BoundaryCorrection& a, const BoundaryCorrection& b) {
            return a.phoneme != b.phoneme ? a.phoneme < b.phoneme : a.edge < b.edge;
        });
    }
    bool mergeWith(const TakeCommand& next) override {
        const auto* move = dynamic_cast<const MoveBoundary*>(&next);
        if (!move || move->phoneme_ != phoneme_ || move->edge_ != edge_) return false;
        time_ = move->time_;  // revert() of this still restores the state before both
        return true;
    }

  private:
    static bool fail(std::string* whyNot, std::string why) {
        if (whyNot) *whyNot = std::move(why);
        return false;
    }
    std::size_t phoneme_;
    BoundaryCorrection::Edge edge_;
    double time_;
};

// A word's edge dragged (moveWordBoundary, take.hpp): the correction is its first phoneme's
// start or last phoneme's end, as a drag of that phoneme edge would record, so "re-align
// around fixes" treats both alike; the corrections of phonemes the drag rescaled follow them.
class MoveWordBoundary final : public SnapshotCommand {
  public:
    MoveWordBoundary(std::size_t word, BoundaryCorrection::Edge edge, double time)
        : word_(word), edge_(edge), time_(time) {}
    std::string name() const override {
        return std::string("Move ") + (edge_ == BoundaryCorrection::Edge::Start ? "start" : "end") +
               " of word " + std::to_string(word_);
    }
    bool canRun(const Take& take, std::string* whyNot) const override {
        auto fail = [&](std::string why) {
            if (whyNot) *whyNot = std::move(why);
            return false;
        };
        if (!take.alignment) return fail("The take is not aligned yet.");
        if (word_ >= take.alignment->words.size())
            return fail("The take has no word " + std::to_string(word_) + ".");
        if (!wordPhonemes(*take.alignment, word_))
            return fail("Word " + std::to_string(word_) + " has no phonemes of its own.");
        if (!std::isfinite(time_)) return fail("The time is not a number.");
        return true;
    }
    void apply(Take& take) override {
        remember(take);
        const std::vector<AlignedPhoneme> before = take.alignment->phonemes;
        const double used = moveWordBoundary(*take.alignment, word_, edge_, time_);
        const auto [first, last] = *wordPhonemes(*take.alignment, word_);
        const std::size_t phoneme = edge_ == BoundaryCorrection::Edge::Start ? first : last;
        const auto& now = take.alignment->phonemes;
        auto& c = take.corrections;
        c.erase(std::remove_if(c.begin(), c.end(),
                               [&](const BoundaryCorrection& x) {
                                   return x.phoneme == phoneme && x.edge == edge_;
                               }),
                c.end());
        for (BoundaryCorrection& x : c) {
            const bool start = x.edge == BoundaryCorrection::Edge::Start;
            const double was = start ? before[x.phoneme].start : before[x.phoneme].end;
            const double is = start ? now[x.phoneme].start : now[x.phoneme].end;
            if (was != is) x.time = is;
        }
        c.push_back({phoneme, edge_, used});
        std::sort(c.begin(), c.end(), [](const BoundaryCorrection& a, const BoundaryCorrection& b) {
            return a.phoneme != b.phoneme ? a.phoneme < b.phoneme : a.edge < b.edge;
        });
    }
    bool mergeWith(const TakeCommand& next) override {
        const auto* move = dynamic_cast<const MoveWordBoundary*>(&next);
        if (!move || move->word_ != word_ || move->edge_ != edge_) return false;
        time_ = move->time_;  // revert() of this still restores the state before both
        return true;
    }

  private:
    std::size_t word_;
    BoundaryCorrection::Edge edge_;
    double time_;
};

class SetAlignment final : public SnapshotCommand {
  public:
    SetAlignment(std::string name, Alignment alignment, bool keepCorrections)
        : name_(std::move(name)), alignment_(std::move(alignment)), keep_(keepCorrections) {}
    std::string name() const override { return name_; }
    bool canRun(const Take&, std::string*) const override { return true; }
    void apply(Take& take) override {
        remember(take);
        take.alignment = alignment_;
        auto& c = take.corrections;
        if (!keep_) c.clear();
        c.erase(std::remove_if(c.begin(), c.end(),
                               [&](const BoundaryCorrection& x) {
                                   return x.phoneme >= alignment_.phonemes.size();
                               }),
                c.end());
    }

  private:
    std::string name_;
    Alignment alignment_;
    bool keep_;
};

class AlignTranscript final : public SnapshotCommand {
  public:
    AlignTranscript(std::string name, std::string transcript, Alignment alignment)
        : name_(std::move(name)),
          transcript_(std::move(transcript)),
          alignment_(std::move(alignment)) {}
    std::string name() const override { return name_; }
    bool canRun(const Take&, std::string*) const override { return true; }
    void apply(Take& take) override {
        remember(take);
        beforeTranscript_ = take.transcript;
        take.transcript = transcript_;
        take.alignment = alignment_;
        take.corrections.clear();
    }
    void revert(Take& take) override {
        SnapshotCommand::revert(take);
        take.transcript = beforeTranscript_;
    }

  private:
    std::string name_, transcript_, beforeTranscript_;
    Alignment alignment_;
};

class ClearCorrections final : public SnapshotCommand {
  public:
    std::string name() const override { return "Clear boundary corrections"; }
    bool canRun(const Take& take, std::string* whyNot) const override {
        if (take.corrections.empty()) {
            if (whyNot) *whyNot = "The take has no corrections.";
            return false;
        }
        return true;
    }
    void apply(Take& take) override {
        remember(take);
        take.corrections.clear();
    }
};

}  // namespace

std::unique_ptr<TakeCommand> makeMoveBoundary(std::size_t phoneme, BoundaryCorrection::Edge edge,
                                              double time) {
    return std::make_unique<MoveBoundary>(phoneme, edge, time);
}

std::unique_ptr<TakeCommand> makeMoveWordBoundary(std::size_t word, BoundaryCorrection::Edge edge,
                                                  double time) {
    return std::make_unique<MoveWordBoundary>(word, edge, time);
}

std::unique_ptr<TakeCommand> makeClearCorrections() {
    return std::make_unique<ClearCorrections>();
}

std::unique_ptr<TakeCommand> makeSetAlignment(Alignment alignment) {
    return std::make_unique<SetAlignment>("Align", std::move(alignment), true);
}

std::unique_ptr<TakeCommand> makeRealign(const Take& take, const AudioClip& recording,
                                         AlignOptions options) {
    options.voice = take.voice;
    Alignment a = alignRecording(recording, take.transcript, options, anchorsOf(take.corrections));
    applyCorrections(a, take.corrections);
    const char* name = !take.alignment            ? "Align"
                       : take.corrections.empty() ? "Re-align"
                                                  : "Re-align around corrections";
    return std::make_unique<SetAlignment>(name, std::move(a), true);
}

std::unique_ptr<TakeCommand> makeAlignTranscript(const Take& take, std::string transcript,
                                                 const AudioClip& recording, AlignOptions options) {
    options.voice = take.voice;
    Alignment a = alignRecording(recording, transcript, options);
    return std::make_unique<AlignTranscript>(
        take.alignment ? "Align the edited transcript" : "Align", std::move(transcript),
        std::move(a));
}

bool TakeHistory::push(Take& take, std::unique_ptr<TakeCommand> command, std::string* whyNot) {
    if (!command) throw std::invalid_argument("TakeHistory::push: null command");
    if (!command->canRun(take, whyNot)) return false;
    command->apply(take);
    if (group_) {
        if (!group_->commands.empty() && group_->commands.back()->mergeWith(*command)) return true;
        group_->commands.push_back(std::move(command));
        return true;
    }
    steps_.resize(position_);
    if (saved_ > static_cast<long long>(position_)) saved_ = -1;
    Step step;
    step.name = command->name();
    step.commands.push_back(std::move(command));
    steps_.push_back(std::move(step));
    ++position_;
    return true;
}

void TakeHistory::cancelGroup(Take& take) {
    if (!group_) throw std::logic_error("TakeHistory: no group is open");
    std::unique_ptr<Step> group = std::move(group_);
    for (auto it = group->commands.rbegin(); it != group->commands.rend(); ++it)
        (*it)->revert(take);
}

bool TakeHistory::undo(Take& take) {
    if (!canUndo()) return false;
    Step& step = steps_[--position_];
    for (auto it = step.commands.rbegin(); it != step.commands.rend(); ++it) (*it)->revert(take);
    return true;
}

bool TakeHistory::redo(Take& take) {
    if (!canRedo()) return false;
    for (auto& c : steps_[position_].commands) c->apply(take);
    ++position_;
    return true;
}

std::string TakeHistory::undoName() const {
    return canUndo() ? steps_[position_ - 1].name : "";
}
std::string TakeHistory::redoName() const {
    return canRedo() ? steps_[position_].name : "";
}

void TakeHistory::beginGroup(std::string name) {
    if (group_) throw std::logic_error("TakeHistory: a group is already open");
    group_ = std::make_unique<Step>();
    group_->name = std::move(name);
}

bool TakeHistory::endGroup() {
    if (!group_) throw std::logic_error("TakeHistory: no group is open");
    std::unique_ptr<Step> group = std::move(group_);
    if (group->commands.empty()) return false;
    steps_.resize(position_);
    if (saved_ > static_cast<long long>(position_)) saved_ = -1;
    steps_.push_back(std::move(*group));
    ++position_;
    return true;
}

}  // namespace articula
