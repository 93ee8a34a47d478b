// Selection on hand-built photon paths: the presets, light-path expressions (matching and not),
// light and object restrictions by name and id, long histories, presets against their
// expressions over every short history, and the automaton against std::regex.
#include "select/hand_paths.h"
#include "select/selection.h"

#include <gtest/gtest.h>
#include <regex>

namespace ls {
namespace {

using test::HandPath;

class SelectionTest : public ::testing::Test {
protected:
    bool accepts(const Selection& selection, LightId light, std::string_view events,
                 const std::vector<ObjectId>& objects) const {
        return selection.accepts(HandPath(scene, light, events, objects).segment());
    }
    bool accepts(const Selection& selection, LightId light, std::string_view events) const {
        return selection.accepts(HandPath(scene, light, events).segment());
    }
    bool matches(const std::string& expression, std::string_view events,
                 LightId light = test::kLamp) const {
        return accepts(Selection::expression(expression, scene), light, events);
    }
    bool matches(const std::string& expression, std::string_view events,
                 const std::vector<ObjectId>& objects, LightId light = test::kLamp) const {
        return accepts(Selection::expression(expression, scene), light, events, objects);
    }

    // Every interaction sequence over D G S T with at most `maxLength` letters.
    static std::vector<std::string> allHistories(size_t maxLength) {
        std::vector<std::string> all{""};
        for (size_t begin = 0; all.back().size() < maxLength;) {
            const size_t end = all.size();
            for (size_t i = begin; i < end; ++i) {
                for (char c : {'D', 'G', 'S', 'T'}) {
                    all.push_back(all[i] + c);
                }
            }
            begin = end;
        }
        return all;
    }

    Scene scene = test::selectionScene();
};

TEST_F(SelectionTest, PresetsJudgeTheStateAtTheSegmentStart) {
    struct Case {
        const char* events;
        bool direct, diffuse, specular, caustic;
    };
    const Case cases[] = {
        {"", true, false, false, false},   {"D", false, true, false, false},
        {"SD", false, true, false, false}, {"DS", false, false, true, true},
        {"DT", false, false, false, true}, {"DG", false, false, false, false},
        {"TTS", false, false, true, true},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.events);
        EXPECT_TRUE(accepts(Selection::preset(SelectionPreset::All), test::kLamp, c.events));
        EXPECT_EQ(accepts(Selection::preset(SelectionPreset::Direct), test::kLamp, c.events),
                  c.direct);
        EXPECT_EQ(accepts(Selection::preset(SelectionPreset::Indirect), test::kLamp, c.events),
                  !c.direct);
        EXPECT_EQ(accepts(Selection::preset(SelectionPreset::Diffuse), test::kLamp, c.events),
                  c.diffuse);
        EXPECT_EQ(accepts(Selection::preset(SelectionPreset::Specular), test::kLamp, c.events),
                  c.specular);
        EXPECT_EQ(accepts(Selection::preset(SelectionPreset::Caustic), test::kLamp, c.events),
                  c.caustic);
    }
}

TEST_F(SelectionTest, PresetsByNameAndTheDefault) {
    for (const char* name : {"all", "direct", "indirect", "diffuse", "specular", "caustic"}) {
        EXPECT_EQ(Selection::preset(name).description(), name);
    }
    EXPECT_EQ(Selection::preset(SelectionPreset::Caustic).description(), "caustic");
    EXPECT_TRUE(accepts(Selection::preset("direct"), test::kLamp, ""));
    EXPECT_FALSE(accepts(Selection::preset("direct"), test::kLamp, "D"));
    const Selection everything;
    EXPECT_EQ(everything.description(), "all");
    EXPECT_TRUE(accepts(everything, test::kPanel, "DGST"));
    try {
        Selection::preset("Caustics");
        FAIL() << "an unknown preset must throw";
    } catch (const SelectionError& e) {
        EXPECT_EQ(e.position(), 0u);
        EXPECT_NE(std::string(e.what()).find("'Caustics'"), std::string::npos) << e.what();
    }
    EXPECT_EQ(Selection::expression("L S+ D", scene).description(), "L S+ D");
}

TEST_F(SelectionTest, ExpressionsMatchTheWholeHistory) {
    struct Case {
        const char* expression;
        std::vector<const char*> matching, other;
    };
    const Case cases[] = {
        {"L", {""}, {"D", "S"}},
        {"L D", {"D"}, {"", "SD", "DD", "G"}},
        {"L S+ D", {"SD", "SSSD"}, {"D", "STD", "SDD", "S"}},
        {"L.*S D", {"SD", "DSD", "TTSD", "SSD"}, {"DS", "SDD", "D"}},
        {"L (S|T)+ D?", {"S", "TS", "STD", "T"}, {"", "D", "SDD", "SGD"}},
        {"L [ST]+ D", {"STD", "SD", "TTD"}, {"SGD", "D", "ST"}},
        {"L [^D]* D", {"GSTD", "D"}, {"DD", "GS"}},
        {"L [ ^ D G ]+", {"ST", "T"}, {"", "SG"}},
        {"L D*", {"", "D", "DDD"}, {"DS", "S"}},
        {"L (D | G S)* T", {"T", "DGST", "GSGST"}, {"GT", "DG", "DGS"}},
        {"L D+?", {"", "DD"}, {"S"}},
        {"L G | L S", {"G", "S"}, {"D", "GS"}},
        {"  L\tS\n D  ", {"SD"}, {"S", "D"}},
        {"L . .", {"DG", "TS"}, {"D", "DGS"}},
        {".*", {"", "DGST"}, {}},
        {"S D", {}, {"SD", "D"}}, // every history starts with L
        {"L L", {}, {"", "D"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.expression);
        for (const char* events : c.matching) {
            EXPECT_TRUE(matches(c.expression, events)) << "L" << events;
        }
        for (const char* events : c.other) {
            EXPECT_FALSE(matches(c.expression, events)) << "L" << events;
        }
    }
}

TEST_F(SelectionTest, LightRestrictionsByNameAndId) {
    for (const char* expression : {"L<lamp> .*", "L<0> .*", "L< lamp > .*", "[L]<lamp> .*"}) {
        SCOPED_TRACE(expression);
        EXPECT_TRUE(matches(expression, "", test::kLamp));
        EXPECT_TRUE(matches(expression, "SD", test::kLamp));
        EXPECT_FALSE(matches(expression, "SD", test::kPanel));
    }
    EXPECT_TRUE(matches("L<panel> D", "D", test::kPanel));
    EXPECT_TRUE(matches("L<1> D", "D", test::kPanel));
    EXPECT_FALSE(matches("L<panel> D", "D", test::kLamp));
    // A bare restriction (any event at an object) on the emission: the object's own light.
    EXPECT_TRUE(matches("<panel> D", "D", test::kPanel));
    EXPECT_FALSE(matches("<panel> D", "D", test::kLamp));
    EXPECT_FALSE(matches("<floor> D", "D", test::kLamp)) << "the floor emits nothing";
    EXPECT_TRUE(matches("L<lamp> .* <mirror> D", "GSD", {test::kWall, test::kMirror, test::kFloor},
                        test::kLamp));
    EXPECT_FALSE(matches("L<lamp> .* <mirror> D", "GSD", {test::kWall, test::kMirror, test::kFloor},
                         test::kPanel));
}

TEST_F(SelectionTest, ObjectRestrictionsByNameAndId) {
    const std::vector<ObjectId> viaMirror{test::kMirror, test::kFloor};
    const std::vector<ObjectId> viaGlass{test::kGlass, test::kFloor};
    for (const char* expression : {"L .* <mirror> D", "L .* S<mirror> D", "L.*S<mirror>D",
                                   "L .* [ST]<mirror> D", "L .* .<mirror> D<floor>"}) {
        SCOPED_TRACE(expression);
        EXPECT_TRUE(matches(expression, "SD", viaMirror));
        EXPECT_FALSE(matches(expression, "SD", viaGlass));
    }
    EXPECT_FALSE(matches("L .* T<mirror> D", "SD", viaMirror)) << "the event still counts";
    // After a space, <name> is an event of its own rather than a restriction of the one before.
    EXPECT_TRUE(matches("L <mirror> D", "SD", viaMirror));
    EXPECT_FALSE(matches("L S <mirror> D", "SD", viaMirror));
    EXPECT_TRUE(matches("L S <floor>", "SD", viaMirror));
    EXPECT_TRUE(matches("L S<2> D", "SD", viaGlass)) << "numeric object id";
    // "1" names object 6: a name wins over the id it spells.
    EXPECT_TRUE(matches("L S<1> D", "SD", {test::kObjectNamedOne, test::kFloor}));
    EXPECT_TRUE(matches("L <3> D", "SD", {test::kWall, test::kFloor}));
    EXPECT_FALSE(matches("L <3> D", "SD", {test::kOtherWall, test::kFloor}));
    EXPECT_TRUE(matches("L (S<mirror>|T<glass>) D", "TD", viaGlass));
    EXPECT_FALSE(matches("L (S<glass>|T<mirror>) D", "TD", viaGlass));
}

TEST_F(SelectionTest, RestrictionsOnlyReachTheLastThreeInteractions) {
    const std::vector<ObjectId> mirrorFirst{test::kMirror, test::kFloor, test::kFloor,
                                            test::kFloor};
    // The mirror is the 3rd last interaction: stored.
    EXPECT_TRUE(matches("L <mirror> D D", "SDD", {test::kMirror, test::kFloor, test::kFloor}));
    // The 4th last: no longer stored, so the restriction never holds.
    EXPECT_FALSE(matches("L <mirror> D D D", "SDDD", mirrorFirst));
    EXPECT_TRUE(matches("L S D D D", "SDDD", mirrorFirst));
    // The light restriction is always known.
    EXPECT_TRUE(matches("L<lamp> S D D D", "SDDD", mirrorFirst));
}

TEST_F(SelectionTest, LongHistoriesMatchTheirStoredSuffix) {
    const std::string nineteen(19, 'D'); // 20 events, the first 6 no longer stored
    std::vector<ObjectId> objects(19, test::kFloor);
    EXPECT_TRUE(matches("L D*", nineteen));
    EXPECT_TRUE(matches("L D+", nineteen));
    EXPECT_TRUE(matches(".* D", nineteen));
    EXPECT_TRUE(matches("L S .*", nineteen)) << "the S may have been among the lost events";
    EXPECT_TRUE(matches("D*", nineteen)) << "as if preceded by anything";
    EXPECT_FALSE(matches("L S*", nineteen));
    EXPECT_FALSE(matches("L D D D", nineteen));
    EXPECT_FALSE(matches("L", nineteen));
    EXPECT_FALSE(matches("L .* S", nineteen));
    // A light restriction still applies to the lost L.
    EXPECT_TRUE(matches("L<lamp> D*", nineteen, test::kLamp));
    EXPECT_FALSE(matches("L<lamp> D*", nineteen, test::kPanel));
    EXPECT_TRUE(matches("(L<lamp> | L<panel>) D*", nineteen, test::kPanel));
    // Object restrictions on lost events never hold; on the last three they do.
    objects[0] = test::kMirror;
    EXPECT_FALSE(matches("L <mirror> D*", nineteen, objects));
    objects[17] = test::kMirror;
    EXPECT_TRUE(matches("L .* <mirror> D", nineteen, objects));
    EXPECT_FALSE(matches("L .* <glass> D", nineteen, objects));
    // Exactly kCapacity events are all stored and matched from the start.
    const std::string thirteen(EventHistory::kCapacity - 1, 'D');
    EXPECT_TRUE(matches("L D*", thirteen));
    EXPECT_FALSE(matches("D*", thirteen));
    EXPECT_FALSE(matches("L D D D", thirteen));
}

TEST_F(SelectionTest, PresetsEqualTheirExpressions) {
    struct Pair {
        SelectionPreset preset;
        const char* expression;
    };
    const Pair pairs[] = {
        {SelectionPreset::All, ".*"},          {SelectionPreset::Direct, "L"},
        {SelectionPreset::Indirect, "L .+"},   {SelectionPreset::Diffuse, "L .* D"},
        {SelectionPreset::Specular, "L .* S"}, {SelectionPreset::Caustic, "L .* [ST]"},
    };
    std::vector<std::string> histories = allHistories(6);
    for (size_t length = 13; length <= 20; ++length) {
        for (char last : {'D', 'G', 'S', 'T'}) {
            histories.push_back(std::string(length - 1, 'G') + last);
        }
    }
    std::vector<std::pair<Selection, Selection>> selections;
    for (const Pair& pair : pairs) {
        selections.emplace_back(Selection::preset(pair.preset),
                                Selection::expression(pair.expression, scene));
    }
    const Selection diffuse = Selection::preset(SelectionPreset::Diffuse);
    const Selection oneDiffuseBounce = Selection::expression("L D", scene);
    for (const std::string& events : histories) {
        const HandPath path(scene, test::kLamp, events);
        const Segment segment = path.segment();
        for (const auto& [preset, expression] : selections) {
            EXPECT_EQ(preset.accepts(segment), expression.accepts(segment))
                << expression.description() << " on L" << events;
        }
        EXPECT_EQ(oneDiffuseBounce.accepts(segment),
                  diffuse.accepts(segment) && segment.interactions() == 1)
            << "L" << events;
    }
}

// Without restrictions an expression is a regular expression over the history's letters: the
// automaton must agree with std::regex on every short history.
TEST_F(SelectionTest, AutomatonAgreesWithStdRegex) {
    const char* expressions[] = {
        "L S+ D",      "L.*S D",         "L (S|T)+ D?",     "L [ST]+ D",         "L D",
        "L (D|G)* S?", "L ((S|T)D)+",    "L (D* S)* T",     "L [^D] (G|.D)*",    ".*T.*",
        "L (S?T?)+ D", "L (D|DS|S)* G?", "(L|D)(S|T)*(D)?", "L ((D|G)+ S+)* T*", "L .? .? D",
    };
    const std::vector<std::string> histories = allHistories(7);
    for (const char* expression : expressions) {
        std::string pattern;
        for (const char* c = expression; *c != '\0'; ++c) {
            pattern += *c == ' ' ? "" : std::string(1, *c);
        }
        const std::regex regex(pattern);
        const Selection selection = Selection::expression(expression, scene);
        size_t matched = 0;
        for (const std::string& events : histories) {
            const bool expected = std::regex_match("L" + events, regex);
            matched += expected ? 1 : 0;
            ASSERT_EQ(accepts(selection, test::kLamp, events), expected)
                << expression << " on L" << events;
        }
        EXPECT_GT(matched, 0u) << expression;
    }
}

} // namespace
} // namespace ls
