// Training-type phases run on the server over the WebSocket: the trainer's
// page (web/js/training) resolves once the server stored the block's
// outcome, and the shell then asks for the next phase. A verification that
// must be tried again comes back as the same phase with the next attempt.
import { el } from './dom.js';
import { runTrainingPhase } from '../training/training_phase.js';

export function render(ctx) {
  const area = el('div', { class: 'training-phase', id: 'training-root' });
  // The trainer builds its own heading; this one is for the shell's focus.
  const heading = el('h2', { class: 'visually-hidden', id: 'phase-title', tabindex: '-1', text: ctx.view.study?.title ?? '' });
  ctx.root.append(heading, area);
  runTrainingPhase(area, {}).then(
    () => {
      document.body.dataset.blockEnded = 'true';
      ctx.refresh();
    },
    (error) => {
      document.body.dataset.blockError = error.message;
      const note = el('p', { class: 'save-status failed', role: 'status', text: ctx.t('training_unavailable') });
      const retry = el('button', { type: 'button', class: 'primary', text: ctx.t('retry') });
      retry.addEventListener('click', () => ctx.refresh());
      area.append(note, retry);
    },
  );
}
