// Picks the trainer's renderer by the block's domain. Every renderer offers
//   drawState(state)          the resting picture (welcome, resume)
//   drawStep(step, frameTime) called inside a requestAnimationFrame callback:
//                             paints the frame that shows the step now (the
//                             page acknowledges that frame's time), and may
//                             animate further frames on its own.
import { CleanupRenderer } from './cleanup_renderer.js';
import { ChaseRenderer } from './chase_renderer.js';
import { SokobanView } from './sokoban_view.js';

// options.onNote(key|null): a renderer's words for the participant (a label
// key, e.g. 'round_win'), shown in the page's note line.
export function createRenderer(canvas, block, environment, options = {}) {
  switch (block.domain) {
    case 'chase':
      return new ChaseRenderer(canvas, { ...environment, sprites: environment.sprites ?? block.sprites });
    case 'sokoban':
      return new SokobanView(canvas, environment, options);
    case 'cleanup':
    default:
      return new CleanupRenderer(canvas, environment);
  }
}
