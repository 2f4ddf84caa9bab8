// Phases that run on the server as a block: training, tutorial and
// verification over the WebSocket session (web/js/training), Raza's practice
// phases over the practice API (web/js/practice). The runner resolves once
// the server stored the phase's end; the shell then asks for the next phase
// (a verification to try again comes back as the same phase, next attempt).
import { el } from './dom.js';

export function blockPhaseModule(run, id) {
  return {
    render(ctx) {
      const area = el('div', { class: `${id}-phase`, id: `${id}-root` });
      // The runner builds its own heading; this one is for the shell's focus.
      const heading = el('h2', { class: 'visually-hidden', id: 'phase-title', tabindex: '-1', text: ctx.view.study?.title ?? '' });
      ctx.root.append(heading, area);
      run(area, ctx.phase, ctx.t).then(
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
    },
  };
}
