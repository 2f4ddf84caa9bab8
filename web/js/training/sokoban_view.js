// The trainer page's view of a Sokoban block, on practice's SokobanRenderer.
// A move is drawn at once, so the frame acknowledged as "drawn" is the one
// that shows it. The `exit` step that ends a round (its `episode_end`)
// draws the next round's start and reports the outcome in words.
import { SokobanRenderer } from './sokoban_renderer.js';

export class SokobanView {
  constructor(canvas, environment, { onNote } = {}) {
    this.renderer = new SokobanRenderer(canvas, environment);
    this.onNote = onNote ?? (() => {});
  }

  drawState(state) {
    this.renderer.draw(state);
  }

  drawStep(step) {
    this.renderer.draw(step.state);
    this.onNote(step.episode_end ? `round_${step.episode_end.outcome}` : null);
  }
}
