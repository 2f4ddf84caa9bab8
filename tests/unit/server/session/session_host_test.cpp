// The one home of live sessions: a block's second connection (a reconnect,
// a second tab) finds the session the first one made; each block gets its
// own; the step loop's state table allows exactly the moves the loop makes.
#include "scripted_page.hpp"

#include "server/session/session_host.hpp"

namespace {

using namespace clicker;
using nlohmann::json;
using clicker::testing::ScriptedPage;
using clicker::testing::scripted_block;
using clicker::testing::resources;
using SessionHostTest = clicker::testing::SessionTest;
using State = session::TrainingSession::State;

} // namespace

TEST_F(SessionHostTest, AReconnectFindsTheBlocksSessionAndAnotherBlockGetsItsOwn)
{
    session::VirtualScheduler s;
    session::route_to_virtual_time(*writer_, s);
    auto shared = std::shared_ptr<session::VirtualScheduler>(&s, [](auto*) {});
    session::SessionHost host({writer_.get(), nullptr, &resources(), nullptr}, [shared] { return shared; });
    const flow::TrainingAssignment first{"participant-1", 3, "training", scripted_block(500, 4), 42, 0};
    const flow::TrainingAssignment second{"participant-1", 4, "training", scripted_block(500, 4), 43, 0};

    auto page = std::make_shared<ScriptedPage>(s);
    const auto a = host.open(first, page);
    page->session = a;
    auto again = std::make_shared<ScriptedPage>(s);
    const auto b = host.open(first, again);
    again->session = b;
    EXPECT_EQ(a, b);
    EXPECT_EQ(host.sessions_started(), 1);
    EXPECT_EQ(host.live_sessions(), 1U);

    auto other = std::make_shared<ScriptedPage>(s);
    const auto c = host.open(second, other);
    other->session = c;
    EXPECT_NE(a, c);
    EXPECT_EQ(host.sessions_started(), 2);
    s.run();
    // The first page was replaced by the second tab; the blocks ran to their
    // step limit and left the registry.
    EXPECT_EQ(page->closed_with, session::close_code::replaced);
    EXPECT_EQ(a->snapshot().stop_reason, "step_limit");
    EXPECT_EQ(c->snapshot().stop_reason, "step_limit");
    EXPECT_EQ(host.live_sessions(), 0U);
    EXPECT_EQ(host.lateness().to_json()["count"], 8);
}

TEST(TrainingSessionStates, OnlyTheLoopsOwnMovesAreAllowed)
{
    using session::TrainingSession;
    std::vector<std::pair<State, State>> moves{
        {State::loading, State::idle},     {State::loading, State::ending}, {State::loading, State::failed},
        {State::idle, State::stepping},    {State::idle, State::ending},    {State::idle, State::failed},
        {State::stepping, State::idle},    {State::stepping, State::ending}, {State::stepping, State::failed},
        {State::ending, State::ended},     {State::ending, State::failed}};
    // A withdrawal stops a session from wherever it is.
    const std::vector<State> all{State::loading, State::idle,  State::stepping, State::ending,
                                 State::ended,   State::failed, State::withdrawn};
    for (const State from : all) {
        if (from != State::withdrawn) {
            moves.emplace_back(from, State::withdrawn);
        }
    }
    int allowed = 0;
    for (const State from : all) {
        for (const State to : all) {
            const bool expected = std::find(moves.begin(), moves.end(), std::make_pair(from, to)) != moves.end();
            EXPECT_EQ(TrainingSession::can_move(from, to), expected)
                << TrainingSession::state_name(from) << " -> " << TrainingSession::state_name(to);
            allowed += TrainingSession::can_move(from, to) ? 1 : 0;
        }
    }
    EXPECT_EQ(allowed, static_cast<int>(moves.size()));
    // Ended and failed are final but for a withdrawal; withdrawn is final.
    for (const State to : all) {
        EXPECT_EQ(TrainingSession::can_move(State::ended, to), to == State::withdrawn);
        EXPECT_EQ(TrainingSession::can_move(State::failed, to), to == State::withdrawn);
        EXPECT_FALSE(TrainingSession::can_move(State::withdrawn, to));
    }
}
