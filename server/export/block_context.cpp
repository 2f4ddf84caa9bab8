#include "server/export/cells.hpp"
#include "server/export/files.hpp"

namespace clicker::exporting {

std::vector<ColumnSpec> block_context_columns()
{
    using Type = ColumnType;
    return {
        {"participant_id", Type::text, "", "UUID", "The participant (random UUID; never an external ID)."},
        {"study", Type::text, "", "a study name", "The study the participant took part in."},
        {"condition", Type::text, "", "a cell label of the study's design, or empty",
         "The between-subjects cell the participant was assigned to (its label)."},
        {"session_id", Type::text, "", "UUID", "The training session: one attempt at one training block."},
        {"phase_index", Type::integer, "", ">= 0", "The block's position in the participant's resolved flow, from 0."},
        {"phase_id", Type::text, "", "a phase id of the study, or empty",
         "The phase's id (with the sequence position inside sequences); empty until the phase was submitted."},
        {"block_number", Type::integer, "", ">= 1",
         "The block's rank among the participant's training-type phases (tutorial, practice, training), from 1; "
         "retries of one phase share it."},
        {"attempt", Type::integer, "", ">= 0", "The attempt at the phase (verification retries), from 0."},
        {"environment", Type::text, "", "an environment of the study", "The environment (its command) trained in."},
        {"learner", Type::text, "", "goal_sabl, contextual_sabl, isabl, m0, m_plus0, tamer, coach, q_sfra, q_sfaa, scripted",
         "The learning algorithm the block ran."},
        {"speed_model", Type::text, "", "a speed model name (fixed, entropy, ...)",
         "How the block set the time between steps."},
        {"target_task", Type::text, "", "a task of the environment, or empty",
         "The task the participant was asked to teach (the block's target_task, else the environment's true task "
         "when the study folder was given to the export); empty when unknown."},
    };
}

void block_context_cells(const TrainingBlock& b, std::vector<Cell>& cells, std::size_t at)
{
    cells[at++] = Cell{b.participant_id};
    cells[at++] = cell(b.study);
    cells[at++] = cell(b.condition);
    cells[at++] = Cell{b.session_id};
    cells[at++] = Cell{b.phase_index};
    cells[at++] = cell(b.phase_id);
    cells[at++] = Cell{b.block_number};
    cells[at++] = Cell{b.attempt};
    cells[at++] = cell(b.environment);
    cells[at++] = cell(b.learner);
    cells[at++] = cell(b.speed_model);
    cells[at++] = cell(b.target_task);
}

} // namespace clicker::exporting
