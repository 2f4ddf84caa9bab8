// The thin-slice page: runs the participant's current training block. The
// study engine's shell replaces this with the full participant flow and
// calls runTrainingPhase for training-type phases.
import { runTrainingPhase } from './training/training_phase.js';

const root = document.getElementById('training-root');
runTrainingPhase(root, {}).then(
  () => { document.body.dataset.blockEnded = 'true'; },
  (error) => { document.body.dataset.blockError = error.message; },
);
