// Light-path expressions: the recursive-descent parser that builds the Glushkov automaton
// (first, last and follow sets of event atoms) while it reads, name resolution against the scene,
// and the bit-parallel simulation over a segment's event history. Grammar: LPE.md.
#include "select/path_expression.h"

#include "select/selection.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <optional>
#include <string>

namespace ls {
namespace {

constexpr Event kEvents[] = {Event::Emission, Event::Diffuse, Event::Glossy, Event::Specular,
                             Event::Transmission};

constexpr uint8_t eventBit(Event e) {
    return static_cast<uint8_t>(1u << static_cast<unsigned>(e));
}

constexpr uint8_t kAnyEvent = eventBit(Event::Emission) | eventBit(Event::Diffuse) |
                              eventBit(Event::Glossy) | eventBit(Event::Specular) |
                              eventBit(Event::Transmission);

std::optional<Event> eventOfLetter(char c) {
    for (Event e : kEvents) {
        if (eventLetter(e) == c) {
            return e;
        }
    }
    return std::nullopt;
}

template <class F> void forEachBit(uint64_t bits, F&& f) {
    for (; bits != 0; bits &= bits - 1) {
        f(std::countr_zero(bits));
    }
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

std::string quoted(char c) {
    if (c >= 0x21 && c <= 0x7E) {
        return std::string("'") + c + "'";
    }
    constexpr char hex[] = "0123456789abcdef";
    const auto byte = static_cast<unsigned char>(c);
    return std::string("byte 0x") + hex[byte >> 4] + hex[byte & 0xF];
}

// At most the first `shown` characters of `text`, with "..." when it is longer.
std::string shortened(std::string_view text, size_t shown) {
    std::string s(text.substr(0, shown));
    if (text.size() > shown) {
        s.append("...");
    }
    return s;
}

constexpr size_t kShownName = 40; // characters of a name that a message quotes at most

std::string quoted(std::string_view name) {
    std::string s(1, '\'');
    s.append(shortened(name, kShownName)).push_back('\'');
    return s;
}

std::string counted(size_t n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// One event atom (one automaton state): the events it takes and its <...> restriction.
struct Atom {
    uint8_t events = 0;
    bool restricted = false;
    LightId light = kNoId;   // restricted, on L: the photon's light must be this (kNoId: never)
    ObjectId object = kNoId; // restricted, on other events: the object hit there must be this
};

// Glushkov sets of a sub-expression: the states that can begin and end a match of it, and
// whether it matches no events at all.
struct Fragment {
    uint64_t first = 0;
    uint64_t last = 0;
    bool nullable = true;
};

class Parser {
public:
    Parser(std::string_view text, const Scene& scene) : text_(text), scene_(scene) {}

    // Reads the whole expression; afterwards `atoms` and `follow` describe the automaton.
    Fragment parse() {
        if (text_.size() > PathExpression::kMaxLength) {
            fail("too long: " + counted(text_.size(), "character") + ", at most " +
                     std::to_string(PathExpression::kMaxLength),
                 PathExpression::kMaxLength);
        }
        skipSpace();
        if (atEnd()) {
            fail("empty expression", 0);
        }
        const Fragment whole = alternation(0, 0);
        if (!atEnd()) { // only a ')' ends an alternation before the end
            fail("unmatched ')'", pos_);
        }
        return whole;
    }

    std::vector<Atom> atoms;           // atom i is state i + 1 (state 0 is the start)
    std::array<uint64_t, 64> follow{}; // the states that may follow each state

private:
    [[noreturn]] void fail(const std::string& message, size_t at) const {
        const bool cut = text_.size() > PathExpression::kMaxQuoted;
        throw SelectionError("light-path expression: " + message + " at position " +
                                 std::to_string(at) + " in \"" +
                                 shortened(text_, PathExpression::kMaxQuoted) + "\"" +
                                 (cut ? " (" + counted(text_.size(), "character") + ")" : ""),
                             at);
    }
    bool atEnd() const { return pos_ >= text_.size(); }
    char peek() const { return atEnd() ? '\0' : text_[pos_]; }
    void skipSpace() {
        while (!atEnd() && isSpace(text_[pos_])) {
            ++pos_;
        }
    }

    // `opener` is what precedes: 0 (the start), '(' or '|', found at `openedAt`.
    Fragment alternation(char opener, size_t openedAt) {
        Fragment whole = sequence(opener, openedAt);
        while (peek() == '|') {
            const size_t bar = pos_++;
            skipSpace();
            const Fragment next = sequence('|', bar);
            whole.first |= next.first;
            whole.last |= next.last;
            whole.nullable = whole.nullable || next.nullable;
        }
        return whole;
    }

    Fragment sequence(char opener, size_t openedAt) {
        if (atEnd() || peek() == '|' || peek() == ')') {
            failEmpty(opener, openedAt);
        }
        Fragment whole;
        while (!atEnd() && peek() != '|' && peek() != ')') {
            whole = concatenate(whole, repetition());
        }
        return whole;
    }

    [[noreturn]] void failEmpty(char opener, size_t openedAt) const {
        if (peek() == '|') {
            fail("nothing to match before '|'", pos_);
        }
        if (opener == '|') {
            fail("nothing to match after '|'", openedAt);
        }
        if (opener == '(') {
            fail(atEnd() ? "unclosed '('" : "empty group '()'", openedAt);
        }
        fail("unmatched ')'", pos_);
    }

    Fragment repetition() {
        Fragment f = primary();
        for (char op = peek(); op == '*' || op == '+' || op == '?'; op = peek()) {
            if (op != '?') { // * and +: a match may run again
                forEachBit(f.last, [&](int state) { follow[state] |= f.first; });
            }
            if (op != '+') { // * and ?: or not at all
                f.nullable = true;
            }
            ++pos_;
            skipSpace();
        }
        return f;
    }

    Fragment primary() {
        const size_t at = pos_;
        const char c = peek();
        if (c == '(') {
            if (depth_ == PathExpression::kMaxDepth) {
                fail("brackets nested too deep: at most " +
                         std::to_string(PathExpression::kMaxDepth) + " levels",
                     at);
            }
            ++depth_;
            ++pos_;
            skipSpace();
            const Fragment group = alternation('(', at);
            --depth_;
            if (atEnd()) {
                fail("unclosed '('", at);
            }
            ++pos_; // the ')'
            skipSpace();
            return group;
        }
        if (c == '*' || c == '+' || c == '?') {
            fail(quoted(c) + " has nothing to repeat", at);
        }
        // A bare restriction is any event at that object; one written right after an event
        // (no space between) restricts that event.
        Atom atom;
        atom.events = c == '<' ? kAnyEvent : single();
        if (peek() == '<') {
            restrict(atom);
        }
        skipSpace();
        return add(atom, at);
    }

    // An event letter, '.' or a class; returns its event set and moves just past it.
    uint8_t single() {
        const char c = peek();
        uint8_t events = 0;
        if (c == '[') {
            events = eventClass();
        } else if (c == '.') {
            events = kAnyEvent;
            ++pos_;
        } else if (const std::optional<Event> e = eventOfLetter(c)) {
            events = eventBit(*e);
            ++pos_;
        } else {
            fail("unexpected " + quoted(c) +
                     "; expected an event (L D G S T), '.', '[', '(' or '<name>'",
                 pos_);
        }
        return events;
    }

    uint8_t eventClass() {
        const size_t at = pos_++;
        skipSpace();
        const bool negated = peek() == '^';
        if (negated) {
            ++pos_;
        }
        uint8_t events = 0;
        for (skipSpace(); peek() != ']'; skipSpace()) {
            if (atEnd()) {
                fail("unclosed '['", at);
            }
            const std::optional<Event> e = eventOfLetter(peek());
            if (!e) {
                fail("unexpected " + quoted(peek()) + " in '[...]'; a class holds L D G S T", pos_);
            }
            events |= eventBit(*e);
            ++pos_;
        }
        ++pos_; // the ']'
        if (events == 0) {
            fail("empty class", at);
        }
        if (negated) {
            events = kAnyEvent & ~events;
            if (events == 0) {
                fail("the class matches no event", at);
            }
        }
        return events;
    }

    // Reads "<name>" and resolves it: a light for an atom that takes only L, else an object.
    void restrict(Atom& atom) {
        const size_t open = pos_;
        const size_t close = text_.find_first_of("<>", open + 1);
        if (close == std::string_view::npos || text_[close] != '>') {
            fail("unclosed '<'", open);
        }
        size_t begin = open + 1, end = close;
        while (begin < end && isSpace(text_[begin])) {
            ++begin;
        }
        while (end > begin && isSpace(text_[end - 1])) {
            --end;
        }
        if (begin == end) {
            fail("empty name in '<>'", open);
        }
        const std::string_view name = text_.substr(begin, end - begin);
        atom.restricted = true;
        if (atom.events == eventBit(Event::Emission)) {
            const bool object = named(scene_.objects, name);
            atom.light =
                resolve(scene_.lights, "light", name, begin,
                        object ? "; it is an object, and a restriction on L names a light" : "");
        } else {
            const bool light = named(scene_.lights, name);
            atom.object = resolve(scene_.objects, "object", name, begin,
                                  light ? "; it is a light: write L<" + std::string(name) +
                                              ">, with no space before '<'"
                                        : "");
            if ((atom.events & eventBit(Event::Emission)) != 0) {
                atom.light = scene_.objects[atom.object].light; // emission at that object
            }
        }
        pos_ = close + 1;
    }

    template <class Item> static bool named(const std::vector<Item>& items, std::string_view name) {
        return std::any_of(items.begin(), items.end(),
                           [&](const Item& item) { return item.name == name; });
    }

    // A unique name first; failing that a numeric id. `hint` follows "no ... named ...".
    template <class Item>
    uint32_t resolve(const std::vector<Item>& items, const std::string& kind, std::string_view name,
                     size_t at, const std::string& hint) const {
        size_t matches = 0;
        uint32_t found = kNoId;
        for (uint32_t id = 0; id < items.size(); ++id) {
            if (items[id].name == name && matches++ == 0) {
                found = id;
            }
        }
        const std::string shown = quoted(name);
        if (matches > 1) {
            fail(shown + " names " + counted(matches, kind) + "; use the numeric " + kind + " id",
                 at);
        }
        if (matches == 1) {
            return found;
        }
        uint64_t id = 0;
        const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), id);
        if (error == std::errc() && end == name.data() + name.size()) {
            if (id >= items.size()) {
                fail(kind + " id " + shortened(name, kShownName) +
                         " is out of range (the scene has " + counted(items.size(), kind) + ")",
                     at);
            }
            return static_cast<uint32_t>(id);
        }
        if (error == std::errc::result_out_of_range) {
            fail(kind + " id " + shortened(name, kShownName) + " is out of range", at);
        }
        fail("no " + kind + " named " + shown + hint, at);
    }

    Fragment add(const Atom& atom, size_t at) {
        if (atoms.size() == PathExpression::kMaxAtoms) {
            fail("too many events: an expression holds at most " +
                     std::to_string(PathExpression::kMaxAtoms) + " event atoms",
                 at);
        }
        atoms.push_back(atom);
        const uint64_t state = uint64_t(1) << atoms.size();
        return {state, state, false};
    }

    Fragment concatenate(const Fragment& a, const Fragment& b) {
        forEachBit(a.last, [&](int state) { follow[state] |= b.first; });
        return {a.first | (a.nullable ? b.first : 0), b.last | (b.nullable ? a.last : 0),
                a.nullable && b.nullable};
    }

    std::string_view text_;
    const Scene& scene_;
    size_t pos_ = 0;
    int depth_ = 0; // '(' open around the current position
};

} // namespace

PathExpression::PathExpression(std::string_view text, const Scene& scene) {
    Parser parser(text, scene);
    const Fragment whole = parser.parse();
    atoms_ = static_cast<int>(parser.atoms.size());
    follow_ = parser.follow;
    follow_[0] = whole.first;
    final_ = whole.last | (whole.nullable ? 1 : 0);
    light_.fill(kNoId);
    object_.fill(kNoId);
    for (int state = 1; state <= atoms_; ++state) {
        const Atom& atom = parser.atoms[state - 1];
        const uint64_t bit = uint64_t(1) << state;
        for (Event e : kEvents) {
            if ((atom.events & eventBit(e)) != 0) {
                accepts_[static_cast<size_t>(e)] |= bit;
                checked_[static_cast<size_t>(e)] |= atom.restricted ? bit : 0;
            }
        }
        light_[state] = atom.light;
        object_[state] = atom.object;
    }
    for (int state = 1; state <= atoms_; ++state) {
        const LightId light = light_[state];
        const bool known = std::any_of(prefixByLight_.begin(), prefixByLight_.end(),
                                       [&](const auto& entry) { return entry.first == light; });
        if (light != kNoId && !known) {
            prefixByLight_.emplace_back(light, reachableAfterUnknownEvents(light));
        }
    }
    prefixOtherLights_ = reachableAfterUnknownEvents(kNoId);
}

uint64_t PathExpression::reachableAfterUnknownEvents(LightId light) const {
    // Unknown events are too old for object restrictions, which then never hold; a light
    // restriction on L is known for every photon.
    const uint64_t onEmission = accepts_[static_cast<size_t>(Event::Emission)];
    uint64_t restricted = 0;
    for (Event e : kEvents) {
        restricted |= checked_[static_cast<size_t>(e)];
    }
    uint64_t allowed = 0;
    for (int state = 1; state <= atoms_; ++state) {
        const uint64_t bit = uint64_t(1) << state;
        const bool lightHolds = (onEmission & bit) != 0 && light != kNoId && light_[state] == light;
        allowed |= (restricted & bit) == 0 || lightHolds ? bit : 0;
    }
    uint64_t reached = 0;
    for (uint64_t frontier = 1; frontier != 0;) {
        uint64_t next = 0;
        forEachBit(frontier, [&](int state) { next |= follow_[state]; });
        next &= allowed;
        frontier = next & ~reached;
        reached |= next;
    }
    return reached;
}

uint64_t PathExpression::prefixStates(LightId light) const {
    for (const auto& [named, states] : prefixByLight_) {
        if (named == light) {
            return states;
        }
    }
    return prefixOtherLights_;
}

bool PathExpression::restrictionHolds(int atom, Event event, int k, const Segment& segment) const {
    if (event == Event::Emission) {
        return light_[atom] == segment.light();
    }
    return k < segment.stored() && object_[atom] == segment.object(k);
}

bool PathExpression::matches(const Segment& segment) const {
    const EventHistory history = segment.history();
    uint64_t states = history.length() > history.stored() ? prefixStates(segment.light()) : 1;
    for (int k = history.stored() - 1; k >= 0; --k) { // oldest stored event first
        const Event event = history.back(k);
        const auto e = static_cast<size_t>(event);
        uint64_t next = 0;
        forEachBit(states, [&](int state) { next |= follow_[state]; });
        next &= accepts_[e];
        forEachBit(next & checked_[e], [&](int atom) {
            next &=
                restrictionHolds(atom, event, k, segment) ? ~uint64_t(0) : ~(uint64_t(1) << atom);
        });
        if (next == 0) {
            return false;
        }
        states = next;
    }
    return (states & final_) != 0;
}

} // namespace ls
