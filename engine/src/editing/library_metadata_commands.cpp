// Commands that change the library as a whole: its metadata, or all of it (imports).
#include "articula/editing/library_commands.hpp"
#include "articula/library/library_rules.hpp"
#include "command_support.hpp"

namespace articula {
namespace {

using detail::quoted;

bool checkPause(const char* what, double s, std::string* why) {
    return detail::checkSeconds(std::string("The ") + what + " pause", s, true, why);
}

class SetLibraryMetadata final : public Command {
  public:
    explicit SetLibraryMetadata(LibraryMetadata m) : value_(std::move(m)) {}
    std::string name() const override { return "Set library properties"; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        const auto& m = value_;
        if (!detail::checkText("The name", m.name, why) ||
            !detail::checkText("The author", m.author, why) ||
            !detail::checkText("The licence", m.license, why) ||
            !detail::checkText("The alphabet", m.alphabet, why) ||
            !detail::checkRule("The language", rules::checkLanguage(m.language), why))
            return false;
        if (!detail::checkSeconds("The default duration", m.defaultDuration, false, why))
            return false;
        if (!checkPause("word", m.pauses.word, why) || !checkPause("comma", m.pauses.comma, why) ||
            !checkPause("sentence", m.pauses.sentence, why))
            return false;
        if (m.unknown == UnknownPolicy::Fallback && m.fallbackPose.empty())
            return cannotRun(why, "Choose the fallback pose for unknown letters.");
        if (!m.fallbackPose.empty() && !lib.findPose(m.fallbackPose))
            return cannotRun(why, "The fallback pose " + quoted(m.fallbackPose) +
                                      " is not a pose of the library.");
        return true;
    }
    void apply(PoseLibrary& lib) override {
        before_ = metadataOf(lib);
        assign(lib, value_);
    }
    void revert(PoseLibrary& lib) override { assign(lib, before_); }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const SetLibraryMetadata*>(&next);
        if (!n) return false;
        value_ = n->value_;
        return true;
    }

  private:
    static void assign(PoseLibrary& lib, const LibraryMetadata& m) {
        lib.name = m.name;
        lib.author = m.author;
        lib.license = m.license;
        lib.language = m.language;
        lib.alphabet = m.alphabet;
        lib.defaultDuration = m.defaultDuration;
        lib.unknown = m.unknown;
        lib.fallbackPose = m.fallbackPose;
        lib.pauses = m.pauses;
    }

    LibraryMetadata value_, before_;
};

class ReplaceLibrary final : public Command {
  public:
    ReplaceLibrary(std::string name, PoseLibrary replacement)
        : name_(std::move(name)), replacement_(std::move(replacement)) {}
    std::string name() const override { return name_; }
    bool canRun(const PoseLibrary&, std::string*) const override { return true; }
    void apply(PoseLibrary& lib) override {
        before_ = std::move(lib);
        lib = replacement_;
    }
    void revert(PoseLibrary& lib) override { lib = std::move(before_); }

  private:
    std::string name_;
    PoseLibrary replacement_, before_;
};

}  // namespace

LibraryMetadata metadataOf(const PoseLibrary& lib) {
    return {lib.name,     lib.author,       lib.license,
            lib.language, lib.alphabet,     lib.defaultDuration,
            lib.unknown,  lib.fallbackPose, lib.pauses};
}

std::unique_ptr<Command> makeSetLibraryMetadata(LibraryMetadata metadata) {
    return std::make_unique<SetLibraryMetadata>(std::move(metadata));
}

std::unique_ptr<Command> makeReplaceLibrary(std::string name, PoseLibrary replacement) {
    return std::make_unique<ReplaceLibrary>(std::move(name), std::move(replacement));
}

}  // namespace articula
