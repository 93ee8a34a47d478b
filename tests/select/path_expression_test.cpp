// Light-path expression compiler: automaton size, the atom limit, and every kind of bad
// expression giving a SelectionError with a clear message and the right 0-based position.
#include "select/hand_paths.h"
#include "select/path_expression.h"
#include "select/selection.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

class PathExpressionTest : public ::testing::Test {
protected:
    // The error `text` gives; fails the test when it compiles.
    SelectionError errorOf(const std::string& text) const {
        try {
            Selection::expression(text, scene);
        } catch (const SelectionError& e) {
            return e;
        }
        ADD_FAILURE() << "\"" << text << "\" compiled";
        return SelectionError("", std::string::npos);
    }

    Scene scene = test::selectionScene();
};

TEST_F(PathExpressionTest, OneStatePerEventAtom) {
    EXPECT_EQ(PathExpression("L", scene).atoms(), 1);
    EXPECT_EQ(PathExpression("L (S|T)+ D?", scene).atoms(), 4);
    EXPECT_EQ(PathExpression("L<lamp> .* <mirror> D", scene).atoms(), 4);
    EXPECT_EQ(PathExpression("((L))[ST]**", scene).atoms(), 2);
}

TEST_F(PathExpressionTest, AtMostSixtyThreeAtoms) {
    std::string text = "L";
    for (int i = 1; i < PathExpression::kMaxAtoms; ++i) {
        text += " D";
    }
    EXPECT_EQ(PathExpression(text, scene).atoms(), PathExpression::kMaxAtoms);
    const SelectionError e = errorOf(text + " S");
    EXPECT_EQ(e.position(), text.size() + 1);
    EXPECT_NE(std::string(e.what()).find("at most 63"), std::string::npos) << e.what();
}

TEST_F(PathExpressionTest, NestingDepthAndLengthAreBoundedAndErrorsQuoteAShortPrefix) {
    const auto nested = [](int depth) {
        return std::string(size_t(depth), '(') + "L" + std::string(size_t(depth), ')');
    };
    EXPECT_EQ(PathExpression(nested(PathExpression::kMaxDepth), scene).atoms(), 1);
    const SelectionError deep = errorOf(nested(PathExpression::kMaxDepth + 1));
    EXPECT_EQ(deep.position(), size_t(PathExpression::kMaxDepth));
    EXPECT_NE(std::string(deep.what()).find("nested too deep"), std::string::npos) << deep.what();

    // 200,000 brackets: refused by length before the parser recurses at all.
    const std::string huge = nested(200000);
    const SelectionError e = errorOf(huge);
    const std::string what = e.what();
    EXPECT_NE(what.find("too long: 400001 characters, at most 4096"), std::string::npos) << what;
    EXPECT_LT(what.size(), 300u) << what;

    // Under the length limit but far too deep: the depth check stops it.
    const SelectionError tooDeep = errorOf(nested(2000));
    EXPECT_NE(std::string(tooDeep.what()).find("nested too deep"), std::string::npos);
    EXPECT_LT(std::string(tooDeep.what()).size(), 300u);

    const std::string longName(3000, 'x');
    const std::string named = errorOf("L .* <" + longName + ">").what();
    EXPECT_NE(named.find("no object named 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...'"),
              std::string::npos)
        << named;
    EXPECT_LT(named.size(), 300u);
}

TEST_F(PathExpressionTest, BadExpressionsNameTheProblemAndItsPosition) {
    struct Case {
        const char* text;
        size_t position;
        const char* message; // part of what()
    };
    const Case cases[] = {
        {"", 0, "empty expression"},
        {"   ", 0, "empty expression"},
        {"L X", 2, "unexpected 'X'"},
        {"L d", 2, "unexpected 'd'"},
        {"L >", 2, "unexpected '>'"},
        {"L ]", 2, "unexpected ']'"},
        {"L \x01", 2, "unexpected byte 0x01"},
        {"L (S D", 2, "unclosed '('"},
        {"L ((S) D", 2, "unclosed '('"},
        {"L (", 2, "unclosed '('"},
        {"L S) D", 3, "unmatched ')'"},
        {")", 0, "unmatched ')'"},
        {"* L", 0, "'*' has nothing to repeat"},
        {"L (+S)", 3, "'+' has nothing to repeat"},
        {"L | ?", 4, "'?' has nothing to repeat"},
        {"L |", 2, "nothing to match after '|'"},
        {"(L | ) D", 3, "nothing to match after '|'"},
        {"| L", 0, "nothing to match before '|'"},
        {"L (|S)", 3, "nothing to match before '|'"},
        {"L S || D", 5, "nothing to match before '|'"},
        {"L ()", 2, "empty group"},
        {"L [SX]", 4, "unexpected 'X' in '[...]'"},
        {"L [S.]", 4, "unexpected '.' in '[...]'"},
        {"L [ST", 2, "unclosed '['"},
        {"L []", 2, "empty class"},
        {"L [^LDGST]", 2, "matches no event"},
        {"L<lamp", 1, "unclosed '<'"},
        {"L<lamp D <mirror> D", 1, "unclosed '<'"},
        {"L<>", 1, "empty name"},
        {"L .* < > D", 5, "empty name"},
        {"L<sun>", 2, "no light named 'sun'"},
        {"L<floor> D", 2, "no light named 'floor'"},
        {"L<mirror> D", 2, "no light named 'mirror'; it is an object"},
        {"L <lamp> D", 3, "no object named 'lamp'; it is a light: write L<lamp>"},
        {"L .* < nothing > D", 7, "no object named 'nothing'"},
        {"L .* S<wall> D", 7, "'wall' names 2 objects"},
        {"L .* <99> D", 6, "object id 99 is out of range (the scene has 7 objects)"},
        {"L<5>", 2, "light id 5 is out of range (the scene has 2 lights)"},
        {"L S<99999999999999999999999>", 4, "object id 99999999999999999999999 is out of range"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        const SelectionError e = errorOf(c.text);
        EXPECT_EQ(e.position(), c.position) << e.what();
        const std::string what = e.what();
        EXPECT_NE(what.find(c.message), std::string::npos) << what;
        EXPECT_NE(what.find("at position " + std::to_string(c.position)), std::string::npos)
            << what;
    }
}

} // namespace
} // namespace ls
