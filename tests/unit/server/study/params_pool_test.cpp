// The flow engine keeps one copy of each distinct phase definition: two
// participants of one cell share every phase's params, a different cell
// shares only what it has in common, and a definition nobody holds is
// forgotten.
#include "server/study/params_pool.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/flow_resolver.hpp"
#include "server/study/study.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace clicker::study;

namespace {

// need-for-speed as shipped: its cells differ in the blocks' speed conditions.
Study need_for_speed_study()
{
    const auto load = load_study(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed",
                                 clicker::phases::standard_catalog());
    EXPECT_TRUE(load.study) << (load.errors.empty() ? "" : load.errors[0].path + ": " + load.errors[0].message);
    return *load.study;
}

std::vector<ResolvedPhase> flow_of(const Study& s, std::size_t cell, std::uint64_t seed, ParamsPool& pool)
{
    std::vector<StudyError> errors;
    auto phases = resolve_flow(s, s.cells.at(cell), seed, errors).phases;
    EXPECT_TRUE(errors.empty());
    pool.share(phases);
    return phases;
}

} // namespace

// Whether every phase of `b` whose definition equals one of `a`'s holds the
// same copy, and the pool holds no two equal definitions.
void expect_shared(const std::vector<ResolvedPhase>& a, const std::vector<ResolvedPhase>& b)
{
    for (const auto& pb : b) {
        for (const auto& pa : a) {
            if (pa.params() == pb.params()) {
                EXPECT_EQ(pa.shared_params.get(), pb.shared_params.get()) << pa.id << " and " << pb.id;
            }
        }
    }
}

TEST(ParamsPool, ParticipantsOfOneCellShareEveryPhaseDefinition)
{
    const Study s = need_for_speed_study();
    ASSERT_GE(s.cells.size(), 2u);
    ParamsPool pool;
    std::vector<std::vector<ResolvedPhase>> flows;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        flows.push_back(flow_of(s, 0, seed, pool)); // the environments' order varies with the seed
    }
    for (std::size_t k = 1; k < flows.size(); ++k) {
        expect_shared(flows.front(), flows[k]);
        EXPECT_NE(flows[k].front().seed, flows.front().front().seed); // the seeds stay each participant's own
    }
    // One copy per distinct definition, however many participants.
    std::vector<const nlohmann::json*> distinct;
    for (const auto& phase : flows.front()) {
        if (std::none_of(distinct.begin(), distinct.end(), [&](const auto* d) { return *d == phase.params(); })) {
            distinct.push_back(&phase.params());
        }
    }
    const std::size_t one_cell = pool.size();
    EXPECT_EQ(one_cell, distinct.size());

    // Another cell differs in its blocks, and shares the rest.
    const auto other = flow_of(s, 1, 99, pool);
    expect_shared(flows.front(), other);
    EXPECT_GT(pool.size(), one_cell);
}

TEST(ParamsPool, ADefinitionNobodyHoldsIsForgotten)
{
    const Study s = need_for_speed_study();
    ParamsPool pool;
    {
        const auto a = flow_of(s, 0, 1, pool);
        EXPECT_GT(pool.size(), 0u);
    }
    EXPECT_EQ(pool.size(), 0u);
}
