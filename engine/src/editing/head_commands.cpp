// Commands that edit the head's rest control net ("grid mode", library_commands.hpp).
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "articula/editing/library_commands.hpp"
#include "articula/library/library_rules.hpp"
#include "command_support.hpp"

namespace articula {
namespace {

constexpr double kPi = 3.14159265358979323846;

class SetControlPoints final : public Command {
  public:
    explicit SetControlPoints(std::vector<ControlPointEdit> edits) : edits_(std::move(edits)) {
        for (const auto& e : edits_) indices_.push_back(e.index);
        std::sort(indices_.begin(), indices_.end());
    }

    std::string name() const override {
        return edits_.size() == 1 ? "Move control point"
                                  : "Move " + std::to_string(edits_.size()) + " control points";
    }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        const auto& head = lib.head;
        const std::size_t n = static_cast<std::size_t>(head.spec.nu) * head.spec.nv;
        if (n == 0 || head.rest.size() != n)
            return cannotRun(why, "The head has no complete control net.");
        if (edits_.empty()) return cannotRun(why, "No control point is selected.");
        if (std::adjacent_find(indices_.begin(), indices_.end()) != indices_.end())
            return cannotRun(
                why, "Control point " +
                         std::to_string(*std::adjacent_find(indices_.begin(), indices_.end())) +
                         " is edited twice.");
        for (const auto& e : edits_) {
            const std::string at = "Control point " + std::to_string(e.index);
            if (e.index < 0 || static_cast<std::size_t>(e.index) >= n)
                return cannotRun(why,
                                 at + " is outside the net of " + std::to_string(n) + " points.");
            const Spherical& s = e.value;
            if (!detail::checkRule(at + ": alpha", rules::checkLongitude(s.alpha), why) ||
                !detail::checkRule(at + ": beta", rules::checkLatitude(s.beta), why) ||
                !detail::checkRule(at + ": r", rules::checkRadius(s.r), why))
                return false;
        }
        return true;
    }
    void apply(PoseLibrary& lib) override {
        before_.clear();
        for (const auto& e : edits_) {
            before_.push_back({e.index, lib.head.rest[e.index]});
            // As the loader reads it: a latitude a rounding beyond a pole is the pole.
            lib.head.rest[e.index] = {e.value.alpha, rules::clampLatitude(e.value.beta), e.value.r};
        }
    }
    void revert(PoseLibrary& lib) override {
        for (auto it = before_.rbegin(); it != before_.rend(); ++it)
            lib.head.rest[it->index] = it->value;
    }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const SetControlPoints*>(&next);
        if (!n || n->indices_ != indices_) return false;
        // Keep our old values (before_, in our edit order) and take the latest positions.
        for (auto& e : edits_)
            for (const auto& ne : n->edits_)
                if (ne.index == e.index) e.value = ne.value;
        return true;
    }

  private:
    std::vector<ControlPointEdit> edits_, before_;
    std::vector<int> indices_;  // sorted
};

}  // namespace

std::unique_ptr<Command> makeSetControlPoints(std::vector<ControlPointEdit> edits) {
    return std::make_unique<SetControlPoints>(std::move(edits));
}

int mirrorControlIndex(const HeadModel& head, int index) {
    const int nu = head.spec.nu, nv = head.spec.nv;
    if (nu <= 0 || index < 0 || index >= nu * nv)
        throw std::out_of_range("mirrorControlIndex: index " + std::to_string(index) +
                                " is outside the " + std::to_string(nu) + " x " +
                                std::to_string(nv) + " net");
    return head.mirrorColumn(index % nu) + nu * (index / nu);
}

std::vector<ControlPointEdit> withMirroredPartners(const HeadModel& head,
                                                   std::vector<ControlPointEdit> edits) {
    std::set<int> explicitIndices;
    for (const auto& e : edits) explicitIndices.insert(e.index);
    std::vector<ControlPointEdit> partners;
    for (auto& e : edits) {
        const int partner = mirrorControlIndex(head, e.index);
        if (partner == e.index) {
            e.value.alpha = std::abs(e.value.alpha) < kPi / 2 ? 0.0 : kPi;
        } else if (!explicitIndices.count(partner)) {
            partners.push_back({partner, {-e.value.alpha, e.value.beta, e.value.r}});
        }
    }
    edits.insert(edits.end(), partners.begin(), partners.end());
    return edits;
}

}  // namespace articula
