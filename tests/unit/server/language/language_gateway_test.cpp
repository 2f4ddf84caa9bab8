// The dog's language model between the study engine and live training: a
// language block gets the dog's prior, the dog learns from the block's
// posterior, the model is stored, and a restart continues it.
#include "server/language/language_gateway.hpp"

#include "learner/language/language_model.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"
#include "server/training/block_spec.hpp"
#include "support/temp_dir.hpp"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <future>
#include <thread>
#include <map>
#include <vector>

namespace {

using clicker::flow::TrainingAssignment;
using clicker::flow::TrainingOutcome;
using clicker::language::LanguageGateway;
using clicker::learner::language::LanguageModel;
using clicker::learner::language::TaskProbability;
using nlohmann::json;

const std::string blue_room = "Move to the blue room";
const std::string blue_task = "agentInRoom(agent0, room1)";
const std::string other_task = "agentInRoom(agent0, room0)";

// The study engine, reduced to what the gateway sees: a participant's
// current block, and the outcomes it is told about.
class FakeStudyEngine final : public clicker::flow::TrainingGateway {
public:
    std::optional<TrainingAssignment> current;
    std::vector<std::pair<TrainingAssignment, TrainingOutcome>> finished;

    std::optional<TrainingAssignment> current_training(std::string_view) override { return current; }
    void training_finished(const TrainingAssignment& a, const TrainingOutcome& o,
                           std::function<void(bool)> done) override
    {
        finished.emplace_back(a, o);
        done(true);
    }
};

clicker::study::StudyResources need_for_speed()
{
    clicker::study::StudyResources r;
    r.environments = clicker::learner::cleanup::load_environments(std::filesystem::path(CLICKER_SOURCE_DIR) /
                                                                  "studies/need-for-speed/environments.json");
    return r;
}

TrainingAssignment language_block(const std::string& dog, int phase_index, const std::string& environment = blue_room)
{
    TrainingAssignment a;
    a.participant_id = "p-1";
    a.phase_index = phase_index;
    a.phase_type = "training";
    a.block = {{"domain", "cleanup"},
               {"environment", environment},
               {"learner", {{"type", "goal_sabl"}, {"task_prior", {{"source", "language"}, {"dog", dog}}}}},
               {"speed", {{"model", "fixed"}, {"interval_ms", 500}}},
               {"stop", {{"finish_button", true}}}};
    return a;
}

const clicker::learner::cleanup::Layout& blue_layout(const clicker::study::StudyResources& r)
{
    return r.environment(blue_room)->layout;
}

// The prior a model gives the blue-room command, over the environment's two hypotheses.
std::map<std::string, double> expected_prior(const LanguageModel& model, const clicker::study::StudyResources& r)
{
    std::map<std::string, double> all;
    for (const auto& t : model.prior(blue_room, blue_layout(r))) {
        all[t.task] = t.probability;
    }
    const double total = all[blue_task] + all[other_task];
    return {{blue_task, all[blue_task] / total}, {other_task, all[other_task] / total}};
}

std::map<std::string, double> given_prior(const TrainingAssignment& a)
{
    const auto& prior = a.block["learner"]["task_prior"];
    EXPECT_EQ(prior["source"], "given");
    std::map<std::string, double> out;
    for (const auto& [task, p] : prior["probabilities"].items()) {
        out[task] = p.get<double>();
    }
    return out;
}

// The block ended with the learner sure of the blue room.
TrainingOutcome believed_blue()
{
    return {"finish_button", true, {{"beliefs", {{blue_task, 0.9}, {other_task, 0.1}}}}};
}

// The posterior learn() needs: every task of the start state, 0 for those the learner did not hold.
std::vector<TaskProbability> full_posterior(const clicker::learner::cleanup::Layout& start, const std::string& sure,
                                            const std::string& unsure)
{
    std::vector<TaskProbability> out;
    for (const auto& g : clicker::learner::language::task_groundings(start)) {
        out.push_back({g.name, g.name == sure ? 0.9 : g.name == unsure ? 0.1 : 0.0});
    }
    return out;
}

std::vector<TaskProbability> full_posterior(const clicker::study::StudyResources& r)
{
    return full_posterior(blue_layout(r), blue_task, other_task);
}

// The yellow-room environment: the learner ended sure of the yellow room.
const std::string yellow_room = "Move to the yellow room";
const std::string yellow_task = "agentInRoom(agent0, room2)";
const std::string blue_in_yellow = "agentInRoom(agent0, room1)";

TrainingOutcome believed_yellow()
{
    return {"finish_button", true, {{"beliefs", {{yellow_task, 0.9}, {blue_in_yellow, 0.1}}}}};
}

class LanguageGatewayTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = clicker::testing::fresh_temp_dir("language");
        db_ = dir_ / "study.sqlite";
        writer_ = std::make_unique<clicker::storage::Writer>(db_, 64);
    }

    // Finishes a block through the gateway and waits until the study engine heard it.
    void finish(LanguageGateway& gateway, const TrainingAssignment& a, const TrainingOutcome& o)
    {
        std::promise<bool> done;
        gateway.training_finished(a, o, [&](bool ok) { done.set_value(ok); });
        ASSERT_TRUE(done.get_future().get());
        // The writer runs jobs in order: a later job's commit means the model row is in.
        std::promise<void> flushed;
        ASSERT_TRUE(writer_->submit({[](SQLite::Database&) {}, [&](bool, const std::string&) { flushed.set_value(); }}));
        flushed.get_future().get();
    }

    std::filesystem::path dir_;
    std::filesystem::path db_;
    std::unique_ptr<clicker::storage::Writer> writer_;
    clicker::study::StudyResources resources_ = need_for_speed();
    FakeStudyEngine engine_;
};

TEST_F(LanguageGatewayTest, AFreshDogGivesTheTaskModelPriorAsAGivenPrior)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = language_block("first", 3);
    const auto a = gateway.current_training("token");
    ASSERT_TRUE(a);
    const auto prior = given_prior(*a);
    const auto expected = expected_prior(LanguageModel{}, resources_);
    ASSERT_EQ(prior.size(), 2u);
    EXPECT_DOUBLE_EQ(prior.at(blue_task), expected.at(blue_task));
    EXPECT_DOUBLE_EQ(prior.at(other_task), expected.at(other_task));
    EXPECT_EQ(a->block["learner"]["task_prior"]["language"]["dog"], "first");
    EXPECT_EQ(a->block["learner"]["task_prior"]["language"]["command"], blue_room);
    // What the session receives parses as an ordinary given prior.
    const auto parsed = clicker::training::parse_block(a->block, "/block");
    ASSERT_TRUE(parsed.spec) << (parsed.errors.empty() ? "" : parsed.errors[0].path + ": " + parsed.errors[0].message);
    EXPECT_EQ(parsed.spec->learner.task_prior, clicker::training::TaskPriorSource::given);
    EXPECT_EQ(parsed.spec->learner.language_dog, "first");
}

TEST_F(LanguageGatewayTest, OtherBlocksPassThroughUnchanged)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = language_block("first", 3);
    engine_.current->block["learner"]["task_prior"] = {{"source", "uniform"}};
    const auto a = gateway.current_training("token");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->block, engine_.current->block);
    engine_.current.reset();
    EXPECT_FALSE(gateway.current_training("token"));
}

TEST_F(LanguageGatewayTest, TheDogLearnsFromItsPosteriorAndStoresTheModel)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = language_block("first", 3);
    const auto first = gateway.current_training("token");
    const double before = given_prior(*first).at(blue_task);
    finish(gateway, *first, believed_blue());
    ASSERT_EQ(engine_.finished.size(), 1u); // the study engine still hears the outcome

    LanguageModel learned;
    ASSERT_TRUE(learned.learn(blue_room, blue_layout(resources_), full_posterior(resources_)));
    engine_.current = language_block("first", 4);
    EXPECT_DOUBLE_EQ(given_prior(*gateway.current_training("token")).at(blue_task),
                     expected_prior(learned, resources_).at(blue_task));

    // One command alone cannot tell colours apart (every machine word learns
    // the same English sentence); a second, contrasting command can.
    engine_.current = language_block("first", 4, yellow_room);
    const auto yellow = gateway.current_training("token");
    finish(gateway, *yellow, believed_yellow());
    const auto& yellow_layout = resources_.environment(yellow_room)->layout;
    ASSERT_TRUE(learned.learn(yellow_room, yellow_layout, full_posterior(yellow_layout, yellow_task, blue_in_yellow)));
    engine_.current = language_block("first", 5);
    const auto third = given_prior(*gateway.current_training("token"));
    EXPECT_DOUBLE_EQ(third.at(blue_task), expected_prior(learned, resources_).at(blue_task));
    EXPECT_GT(third.at(blue_task), before + 0.1); // "blue" now points at the blue room

    SQLite::Database db(db_.string(), SQLite::OPEN_READONLY);
    SQLite::Statement s(db, "SELECT dog, phase_index, attempt, command, prior, posterior, model FROM language_models "
                            "ORDER BY phase_index");
    ASSERT_TRUE(s.executeStep());
    EXPECT_EQ(s.getColumn(0).getString(), "first");
    EXPECT_EQ(s.getColumn(1).getInt(), 3);
    EXPECT_EQ(s.getColumn(2).getInt(), 0);
    EXPECT_EQ(s.getColumn(3).getString(), blue_room);
    EXPECT_DOUBLE_EQ(json::parse(s.getColumn(4).getString())[blue_task].get<double>(), before);
    EXPECT_DOUBLE_EQ(json::parse(s.getColumn(5).getString())[blue_task].get<double>(), 0.9);
    ASSERT_TRUE(s.executeStep());
    EXPECT_EQ(s.getColumn(3).getString(), yellow_room);
    EXPECT_EQ(LanguageModel::deserialise(s.getColumn(6).getString()), learned);
    EXPECT_FALSE(s.executeStep());
}

// clicker serve learns on a thread of its own, off the I/O threads: the
// study engine hears the outcome from there, after the dog learned.
TEST_F(LanguageGatewayTest, LearningOffloadedRunsThereAndTheEngineHearsAfterIt)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    std::thread::id ran_on;
    std::vector<std::thread> threads;
    gateway.offload_to([&](std::function<void()> work) {
        threads.emplace_back([&ran_on, work = std::move(work)] {
            ran_on = std::this_thread::get_id();
            work();
        });
    });
    engine_.current = language_block("first", 3);
    finish(gateway, *gateway.current_training("token"), believed_blue());
    ASSERT_EQ(threads.size(), 1u);
    threads[0].join();
    EXPECT_NE(ran_on, std::this_thread::get_id());
    ASSERT_EQ(engine_.finished.size(), 1u);
    LanguageModel learned;
    ASSERT_TRUE(learned.learn(blue_room, blue_layout(resources_), full_posterior(resources_)));
    engine_.current = language_block("first", 4);
    EXPECT_DOUBLE_EQ(given_prior(*gateway.current_training("token")).at(blue_task),
                     expected_prior(learned, resources_).at(blue_task));
    // A block that is not a language block is reported in place.
    engine_.current->block["learner"]["task_prior"] = {{"source", "uniform"}};
    finish(gateway, *engine_.current, believed_blue());
    EXPECT_EQ(threads.size(), 1u);
    EXPECT_EQ(engine_.finished.size(), 2u);
}

// A WebSocket asks for its assignment through current_training_then: a
// language block's prior is computed where learning runs, any other
// assignment is answered in place.
TEST_F(LanguageGatewayTest, OnlyALanguageBlocksAssignmentIsAnsweredFromTheOffloadThread)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    std::vector<std::function<void()>> queued;
    gateway.offload_to([&](std::function<void()> work) { queued.push_back(std::move(work)); });
    std::optional<TrainingAssignment> answer;
    const auto keep = [&](std::optional<TrainingAssignment> a) { answer = std::move(a); };

    engine_.current = language_block("first", 3);
    gateway.current_training_then("token", keep);
    EXPECT_FALSE(answer);           // waiting on the offload thread
    ASSERT_EQ(queued.size(), 1u);
    queued[0]();
    ASSERT_TRUE(answer);
    EXPECT_EQ(given_prior(*answer).size(), 2u); // resolved there

    answer.reset();
    engine_.current->block["learner"]["task_prior"] = {{"source", "uniform"}};
    gateway.current_training_then("token", keep);
    ASSERT_TRUE(answer); // in place
    EXPECT_EQ(answer->block, engine_.current->block);
    engine_.current.reset();
    gateway.current_training_then("token", keep);
    EXPECT_FALSE(answer);
    EXPECT_EQ(queued.size(), 1u);
}

TEST_F(LanguageGatewayTest, AReportedBlockIsLearnedFromOnce)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = language_block("first", 3);
    const auto a = gateway.current_training("token");
    finish(gateway, *a, believed_blue());
    finish(gateway, *a, believed_blue());
    LanguageModel once;
    ASSERT_TRUE(once.learn(blue_room, blue_layout(resources_), full_posterior(resources_)));
    engine_.current = language_block("first", 4);
    EXPECT_DOUBLE_EQ(given_prior(*gateway.current_training("token")).at(blue_task),
                     expected_prior(once, resources_).at(blue_task));
    SQLite::Database db(db_.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM language_models").getInt(), 1);
}

TEST_F(LanguageGatewayTest, EachDogHasItsOwnModelAndARestartContinuesThem)
{
    {
        LanguageGateway gateway(engine_, resources_, *writer_);
        engine_.current = language_block("first", 3);
        finish(gateway, *gateway.current_training("token"), believed_blue());
    }
    LanguageModel learned;
    ASSERT_TRUE(learned.learn(blue_room, blue_layout(resources_), full_posterior(resources_)));

    LanguageGateway restarted(engine_, resources_, *writer_);
    SQLite::Database db(db_.string(), SQLite::OPEN_READONLY);
    restarted.restore(db);
    engine_.current = language_block("first", 4);
    EXPECT_DOUBLE_EQ(given_prior(*restarted.current_training("token")).at(blue_task),
                     expected_prior(learned, resources_).at(blue_task));
    engine_.current = language_block("second", 5); // a new dog that behaves differently starts fresh
    EXPECT_DOUBLE_EQ(given_prior(*restarted.current_training("token")).at(blue_task),
                     expected_prior(LanguageModel{}, resources_).at(blue_task));
    // The restored gateway knows phase 3 was learned from already.
    engine_.current = language_block("first", 3);
    finish(restarted, *restarted.current_training("token"), believed_blue());
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM language_models").getInt(), 1);
}

// Memory holds the dogs of participants who may still train: a finished
// participant's dogs leave it (their models are stored), and a restart reads
// back only the unfinished participants' dogs.
TEST_F(LanguageGatewayTest, AFinishedParticipantsDogsLeaveMemoryAndARestartSkipsThem)
{
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = language_block("first", 3);
    TrainingOutcome outcome = believed_blue();
    outcome.summary["strategy_beliefs"] = {{"balanced", 0.2}, {"R+/P-", 0.5}, {"R-/P+", 0.3}};
    finish(gateway, *gateway.current_training("token"), outcome);
    engine_.current = language_block("first", 4);
    engine_.current->participant_id = "p-2";
    finish(gateway, *gateway.current_training("token"), believed_blue());
    engine_.current = language_block("second", 5);
    engine_.current->participant_id = "p-2";
    ASSERT_TRUE(gateway.current_training("token"));
    EXPECT_EQ(gateway.dogs_in_memory(), 2u); // p-2's second dog has not learned: it is the start model

    gateway.forget("p-2");
    EXPECT_EQ(gateway.dogs_in_memory(), 1u);
    gateway.forget("p-1");
    EXPECT_EQ(gateway.dogs_in_memory(), 0u);
    // A forgotten participant's late reports (a block learned from already,
    // or one that ended after a timeout released them) learn and store
    // nothing; the study engine still hears them (and refuses them).
    engine_.current = language_block("first", 3);
    finish(gateway, *engine_.current, believed_blue());
    engine_.current = language_block("first", 7);
    finish(gateway, *engine_.current, believed_blue());
    EXPECT_EQ(gateway.dogs_in_memory(), 0u);
    EXPECT_EQ(engine_.finished.size(), 4u);
    {
        SQLite::Database db(db_.string(), SQLite::OPEN_READONLY);
        EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM language_models").getInt(), 2);
    }

    // p-1 completed, p-2 is still active: a restart holds p-2's dog only.
    SQLite::Database rw(db_.string(), SQLite::OPEN_READWRITE);
    for (const auto& [id, status] : {std::pair{"p-1", "completed"}, std::pair{"p-2", "active"}}) {
        SQLite::Statement insert(rw, "INSERT INTO participants (participant_id, token, study, source, seed, status, "
                                     "created_us, last_active_us) VALUES (?, ?, 'need-for-speed', 'direct', 1, ?, 0, 0)");
        insert.bind(1, id);
        insert.bind(2, std::string("token-") + id);
        insert.bind(3, status);
        insert.exec();
    }
    LanguageGateway restarted(engine_, resources_, *writer_);
    SQLite::Database db(db_.string(), SQLite::OPEN_READONLY);
    restarted.restore(db);
    EXPECT_EQ(restarted.dogs_in_memory(), 1u);
    LanguageModel learned;
    ASSERT_TRUE(learned.learn(blue_room, blue_layout(resources_), full_posterior(resources_)));
    engine_.current = language_block("first", 6);
    engine_.current->participant_id = "p-2";
    EXPECT_DOUBLE_EQ(given_prior(*restarted.current_training("token")).at(blue_task),
                     expected_prior(learned, resources_).at(blue_task));
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM language_models").getInt(), 2);
}

TEST_F(LanguageGatewayTest, APretrainedDogStartsFromTheStudysModel)
{
    // A hand-written training set: two rooms named by their colours.
    resources_.data_files["pretrained_dog"] = json::parse(R"({
      "format": "clicker-language-model/1",
      "options": {"em_iterations": 10, "pseudo_count": 0.1, "weight_threshold": 5e-5, "max_components": 12},
      "dataset": [{"command": ["move", "to", "the", "blue", "room"],
                   "sentences": [{"tokens": ["agentInRoom", "agent", "room", "roomIsBlue", "room"], "weight": 1.0}]},
                  {"command": ["move", "to", "the", "green", "room"],
                   "sentences": [{"tokens": ["agentInRoom", "agent", "room", "roomIsGreen", "room"], "weight": 1.0}]}]
    })");
    const auto pretrained = LanguageModel::deserialise(resources_.data_files["pretrained_dog"].dump());
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = language_block("first", 3);
    engine_.current->block["learner"]["task_prior"]["pretrained"] = "pretrained_dog";
    const auto prior = given_prior(*gateway.current_training("token"));
    EXPECT_DOUBLE_EQ(prior.at(blue_task), expected_prior(pretrained, resources_).at(blue_task));
    EXPECT_GT(prior.at(blue_task), expected_prior(LanguageModel{}, resources_).at(blue_task));
}

} // namespace

// "strategy_prior": "carry": a dog's block starts from the strategy
// posterior its previous block ended with (here 0.2 / 0.5 / 0.3 over the
// 2015 set, renormalised over the block's strategies); its first block, a
// `reset` block and another dog keep their own priors.
TEST_F(LanguageGatewayTest, ACarryBlockStartsFromTheDogsLastStrategyPosterior)
{
    const auto carry_block = [](const std::string& dog, int phase, const char* rule = "carry") {
        TrainingAssignment a = language_block(dog, phase);
        a.block["learner"]["strategy_prior"] = rule;
        return a;
    };
    const auto priors = [](const TrainingAssignment& a) {
        std::map<std::string, double> out;
        for (const auto& s : a.block["learner"].value("strategies", json::array())) {
            out[s["name"].get<std::string>()] = s["prior"].get<double>();
        }
        return out;
    };
    LanguageGateway gateway(engine_, resources_, *writer_);
    engine_.current = carry_block("first", 3);
    const auto first = gateway.current_training("token");
    EXPECT_FALSE(first->block["learner"].contains("strategy_prior_from")); // nothing to carry yet
    EXPECT_TRUE(priors(*first).empty());                                 // the block's own (the 2015 set)
    TrainingOutcome outcome = believed_blue();
    outcome.summary["strategy_beliefs"] = {{"balanced", 0.2}, {"R+/P-", 0.5}, {"R-/P+", 0.3}};
    finish(gateway, *first, outcome);

    engine_.current = carry_block("first", 4);
    const auto second = gateway.current_training("token");
    const auto p = priors(*second);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_DOUBLE_EQ(p.at("balanced"), 0.2);
    EXPECT_DOUBLE_EQ(p.at("R+/P-"), 0.5);
    EXPECT_DOUBLE_EQ(p.at("R-/P+"), 0.3);
    EXPECT_EQ(second->block["learner"]["strategy_prior_from"], (json{{"phase_index", 3}, {"attempt", 0}}));
    // The carried block is still a valid block.
    EXPECT_TRUE(clicker::training::parse_block(second->block, "/b").errors.empty());

    // Two strategies listed: the carried values renormalised over them (0.2 / 0.7, 0.5 / 0.7).
    TrainingAssignment two = carry_block("first", 5);
    two.block["learner"]["strategies"] = json::array(
        {{{"name", "balanced"}, {"mu_plus", 0.75}, {"mu_minus", 0.75}, {"epsilon", 0.1}, {"prior", 0.5}},
         {{"name", "R+/P-"}, {"mu_plus", 0.75}, {"mu_minus", 0.85}, {"epsilon", 0.1}, {"prior", 0.5}}});
    engine_.current = two;
    const auto p2 = priors(*gateway.current_training("token"));
    EXPECT_DOUBLE_EQ(p2.at("balanced"), 0.2 / 0.7);
    EXPECT_DOUBLE_EQ(p2.at("R+/P-"), 0.5 / 0.7);

    engine_.current = carry_block("first", 6, "reset");
    EXPECT_TRUE(priors(*gateway.current_training("token")).empty());
    engine_.current = carry_block("second", 7);
    EXPECT_FALSE(gateway.current_training("token")->block["learner"].contains("strategy_prior_from"));
}
