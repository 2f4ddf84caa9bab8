#include "learner/language/ibm2.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner::language;

namespace {

// Two examples, one sentence each, weight 1:
//   "go blue" <- A B      and      "go" <- A
std::vector<TrainingExample> corpus()
{
    return {{{"go", "blue"}, {{{"A", "B"}, 1.0}}}, {{"go"}, {{{"A"}, 1.0}}}};
}

} // namespace

TEST(Ibm2, UntrainedGivesEveryPairProbabilityOne)
{
    const Ibm2Model m;
    EXPECT_EQ(m.probability({"A", "B"}, {"go", "blue"}), 1.0);
}

// One EM round from the uniform start. Every expected alignment is uniform:
// 1/3 over {null, A, B} for the first example, 1/2 over {null, A} for the
// second. Counts: c(go,null) = c(go,A) = 1/3 + 1/2 = 5/6, c(go,B) = 1/3,
// c(blue, .) = 1/3; c(null) = c(A) = 7/6, c(B) = 2/3. With alpha = 0.1 and
// N = 2: r(go|A) = (0.1 + 5/6) / (0.2 + 7/6) = 28/41, r(blue|A) = 13/41,
// r(go|B) = r(blue|B) = (0.1 + 1/3) / (0.2 + 2/3) = 1/2.
TEST(Ibm2, OneEmRoundMatchesHandCounts)
{
    Ibm2Model m(0.1);
    m.train(corpus(), 1);
    EXPECT_NEAR(m.word_probability("go", "A"), 28.0 / 41.0, 1e-15);
    EXPECT_NEAR(m.word_probability("blue", "A"), 13.0 / 41.0, 1e-15);
    EXPECT_NEAR(m.word_probability("go", null_word), 28.0 / 41.0, 1e-15);
    EXPECT_NEAR(m.word_probability("go", "B"), 0.5, 1e-15);
    EXPECT_NEAR(m.word_probability("go", "Z"), 0.5, 1e-15); // never-seen machine word: 1/N
    EXPECT_EQ(m.word_probability("zebra", "A"), 0.0);
    EXPECT_EQ(m.length_probability(2, 2), 1.0);
    EXPECT_EQ(m.length_probability(1, 2), 0.0);
    EXPECT_NEAR(m.alignment_probability(2, 1, 2, 2), 1.0 / 3.0, 1e-15);

    // P(go blue | A B) = (1/3 (28/41 + 28/41 + 1/2)) (1/3 (13/41 + 13/41 + 1/2)) = (153/246)(93/246)
    EXPECT_NEAR(m.probability({"A", "B"}, {"go", "blue"}), (153.0 / 246.0) * (93.0 / 246.0), 1e-15);
    // P(go | A) = 1/2 (28/41 + 28/41)
    EXPECT_NEAR(m.probability({"A"}, {"go"}), 28.0 / 41.0, 1e-15);
    // An unknown word is a factor 1.
    EXPECT_NEAR(m.probability({"A", "B"}, {"go", "zebra"}), 153.0 / 246.0, 1e-15);
    // Length pair never seen, with a command length that was seen: 0.
    EXPECT_EQ(m.probability({"A", "B"}, {"go"}), 0.0);
    // Command length never seen: 1 for every sentence.
    EXPECT_EQ(m.probability({"A"}, {"go", "go", "go"}), 1.0);
}

// The second round's alignment: posteriors with the round-1 word table.
// First example, i = 1 ("go"): (28/41, 28/41, 1/2) normalised = (56, 56, 41)/153;
// i = 2 ("blue"): (13/41, 13/41, 1/2) normalised = (26, 26, 41)/93.
TEST(Ibm2, SecondEmRoundMovesTheAlignment)
{
    Ibm2Model m(0.1);
    m.train(corpus(), 2);
    EXPECT_NEAR(m.alignment_probability(0, 1, 2, 2), 56.0 / 153.0, 1e-15);
    EXPECT_NEAR(m.alignment_probability(2, 1, 2, 2), 41.0 / 153.0, 1e-15);
    EXPECT_NEAR(m.alignment_probability(1, 2, 2, 2), 26.0 / 93.0, 1e-15);
    EXPECT_NEAR(m.alignment_probability(2, 2, 2, 2), 41.0 / 93.0, 1e-15);
    EXPECT_NEAR(m.alignment_probability(1, 1, 1, 1), 0.5, 1e-15);
}

TEST(Ibm2, RejectsBadTrainingData)
{
    Ibm2Model m;
    EXPECT_THROW(m.train({{{}, {{{"A"}, 1.0}}}}, 1), std::invalid_argument);
    EXPECT_THROW(m.train({{{"go"}, {{{"A"}, 0.0}}}}, 1), std::invalid_argument);
    EXPECT_THROW(m.train({{{"go"}, {{{}, 1.0}}}}, 1), std::invalid_argument);
    EXPECT_THROW(Ibm2Model(0.0), std::invalid_argument);
}

TEST(Ibm2, ParametersRoundTripThroughTheConstructor)
{
    Ibm2Model m;
    m.train(corpus(), 3);
    const Ibm2Model copy(m.parameters());
    EXPECT_EQ(copy.parameters(), m.parameters());
    EXPECT_EQ(copy.probability({"A", "B"}, {"go", "blue"}), m.probability({"A", "B"}, {"go", "blue"}));
    Ibm2Parameters bad = m.parameters();
    bad.alignment.begin()->second.pop_back();
    EXPECT_THROW(Ibm2Model{bad}, std::invalid_argument);
}
