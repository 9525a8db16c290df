#include "articula/io/strict_json.hpp"

#include <unordered_set>

#include "articula/io/utf8.hpp"

namespace articula {
namespace {

// Builds the document itself (instead of nlohmann's DOM parser) to see every key and
// number as it arrives. Members are appended to the ordered map's vector directly: its own
// insert searches linearly, which would make a large object quadratic.
class Builder : public nlohmann::json_sax<OrderedJson> {
  public:
    Builder(std::string_view text, const JsonLimits& limits) : text_(text), limits_(limits) {}

    bool null() override { return put(nullptr); }
    bool boolean(bool v) override { return put(v); }
    bool number_integer(number_integer_t v) override { return put(v); }
    bool number_unsigned(number_unsigned_t v) override { return put(v); }
    bool number_float(number_float_t v, const string_t&) override { return put(v); }
    bool string(string_t& v) override { return put(std::move(v)); }
    bool binary(binary_t&) override { return put(nullptr); }  // not produced for text JSON

    bool start_object(std::size_t) override { return open(OrderedJson::object()); }
    bool start_array(std::size_t) override { return open(OrderedJson::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
        Frame& f = stack_.back();
        f.key = k;
        f.duplicate = !f.keys.insert(std::move(k)).second;
        if (f.duplicate)
            problems_.push_back(
                {"duplicate key \"" + f.key + "\" (the last one is used)", pointer(), 0, 0, false});
        return true;
    }

    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::detail::exception& ex) override {
        // position counts the bytes read, so the offending byte is position - 1; a number
        // overflow is reported after the whole number was read, so point at its start.
        std::size_t offset = position > 0 ? position - 1 : 0;
        JsonProblem p;
        const std::string what = ex.what();
        // A well-formed but unexpected token ("unexpected string literal") is reported at
        // its first character; lexical errors ("invalid literal") where reading stopped.
        if (what.find(" - unexpected end of input") != std::string::npos)
            offset = text_.size();
        else if (what.find(" - unexpected ") != std::string::npos && position >= token.size())
            offset = position - token.size();
        if (ex.id == 406) {
            offset = position >= token.size() ? position - token.size() : 0;
            p.message = "number " + token + " is out of range (not a finite double)";
            p.pointer = pointer();
        } else {
            p.message = syntaxMessage(what);
        }
        const LineColumn lc = LineIndex(text_).at(offset);
        p.line = lc.line;
        p.column = lc.column;
        problems_.push_back(std::move(p));
        return false;
    }

    OrderedJson& root() { return root_; }
    std::vector<JsonProblem>& problems() { return problems_; }

  private:
    struct Frame {
        OrderedJson* node;
        std::string key;                       // the member being read (objects)
        bool duplicate = false;                // key was seen before: replace that member
        std::unordered_set<std::string> keys;  // seen so far (objects)
    };

    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error while
    // parsing array - unexpected end of input; expected ']'" -> "syntax error: unexpected
    // end of input; expected ']'" (the position is reported separately, in code points).
    static std::string syntaxMessage(const std::string& what) {
        std::string m = what;
        if (const auto c = m.find("column "); c != std::string::npos)
            if (const auto colon = m.find(": ", c); colon != std::string::npos)
                m = m.substr(colon + 2);
        if (m.rfind("syntax error while parsing ", 0) == 0) {
            if (const auto dash = m.find(" - "); dash != std::string::npos) m = m.substr(dash + 3);
        }
        return "syntax error: " + validUtf8(m);
    }

    // The "last read" text may hold the very bytes that are not UTF-8; messages must be.
    static std::string validUtf8(const std::string& s) {
        std::string out;
        for (const CodePoint& cp : decodeUtf8(s, Utf8Mode::Lenient).codePoints)
            appendUtf8(out, cp.value);
        return out;
    }

    std::string pointer() const {
        std::string p;
        for (std::size_t k = 0; k < stack_.size(); ++k) {
            const Frame& f = stack_[k];
            p += '/';  // appended separately: GCC 12 warns falsely on "/" + std::string&&
            if (f.node->is_object()) {
                p += jsonPointerEscape(f.key);
            } else {
                // An enclosing array's last element is the open container; the innermost
                // array's next element is the value being read.
                const std::size_t n = f.node->size();
                p += std::to_string(k + 1 < stack_.size() && n > 0 ? n - 1 : n);
            }
        }
        return p;
    }

    bool limit(const std::string& what) {
        problems_.push_back({what, pointer(), 0, 0, true});
        return false;
    }

    // Places v in the current container (or as the root); returns null on a limit.
    OrderedJson* insert(OrderedJson&& v) {
        if (++values_ > limits_.maxValues) {
            limit("the document has more than " + std::to_string(limits_.maxValues) + " values");
            return nullptr;
        }
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& f = stack_.back();
        if (f.node->size() >= limits_.maxContainerSize) {
            limit(std::string(f.node->is_object() ? "object has more than "
                                                  : "array has more than ") +
                  std::to_string(limits_.maxContainerSize) +
                  (f.node->is_object() ? " members" : " elements"));
            return nullptr;
        }
        if (f.node->is_object()) {
            auto& obj = f.node->get_ref<OrderedJson::object_t&>();
            using Base = std::vector<OrderedJson::object_t::value_type>;
            Base& members = static_cast<Base&>(obj);
            if (f.duplicate)  // the last one is used (rare: a linear search is fine)
                for (auto& member : members)
                    if (member.first == f.key) {
                        member.second = std::move(v);
                        return &member.second;
                    }
            members.emplace_back(f.key, std::move(v));
            return &members.back().second;
        }
        auto& arr = f.node->get_ref<OrderedJson::array_t&>();
        arr.push_back(std::move(v));
        return &arr.back();
    }

    template <class V>
    bool put(V&& v) {
        return insert(OrderedJson(std::forward<V>(v))) != nullptr;
    }

    bool open(OrderedJson&& container) {
        if (stack_.size() >= limits_.maxDepth)
            return limit("nested deeper than " + std::to_string(limits_.maxDepth) + " levels");
        OrderedJson* node = insert(std::move(container));
        if (node == nullptr) return false;
        stack_.push_back({node, {}, false, {}});
        return true;
    }

    bool close() {
        stack_.pop_back();
        return true;
    }

    std::string_view text_;
    JsonLimits limits_;
    OrderedJson root_;
    std::vector<Frame> stack_;
    std::vector<JsonProblem> problems_;
    std::size_t values_ = 0;
};

}  // namespace

bool StrictJson::ok() const {
    for (const auto& p : problems)
        if (p.fatal) return false;
    return true;
}

StrictJson parseStrictJson(std::string_view text, const JsonLimits& limits) {
    StrictJson out;
    // nlohmann's lexer takes a NUL byte for the end of the input: "{...}\0garbage" would
    // parse as "{...}". JSON text cannot contain one (RFC 8259), so it is an error, here.
    if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < nul; ++i) {
            const auto c = static_cast<unsigned char>(text[i]);
            if (c == '\n') {
                ++line;
                column = 1;
            } else if ((c & 0xC0) != 0x80) {
                ++column;
            }
        }
        out.problems.push_back(
            {"syntax error: a NUL byte (JSON text cannot contain one)", "", line, column, true});
        return out;
    }
    Builder builder(text, limits);
    bool parsed = false;
    try {
        parsed = OrderedJson::sax_parse(text.begin(), text.end(), &builder);
    } catch (const std::exception& e) {  // e.g. bad_alloc on a pathological input
        builder.problems().push_back({std::string("cannot parse: ") + e.what(), "", 0, 0, true});
    }
    out.problems = std::move(builder.problems());
    if (parsed && out.ok()) out.value = std::move(builder.root());
    if (!parsed && out.ok())  // stopped without saying why (should not happen)
        out.problems.push_back({"the document could not be parsed", "", 0, 0, true});
    return out;
}

std::string jsonPointerEscape(std::string_view token) {
    std::string out;
    out.reserve(token.size());
    for (char c : token) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

}  // namespace articula
