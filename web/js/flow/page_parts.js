// Pieces every phase page shares: the titled section whose heading (the
// page's only h1) takes focus when the page appears (keyboard and
// screen-reader users start at the top), and the submit line that says
// "saving", then either goes on or states the failure in the study's words
// and lets the participant retry.
import { el } from './dom.js';

export function phaseSection(ctx, title) {
  const heading = el('h1', { class: 'phase-title', id: 'phase-title', tabindex: '-1', text: title || '' });
  const section = el('section', { class: `phase phase-${ctx.phase.type}`, 'aria-labelledby': 'phase-title' }, heading);
  return { section, heading };
}

export class SubmitLine {
  constructor(ctx) {
    this.ctx = ctx;
    this.node = el('p', { class: 'save-status', id: 'save-status', role: 'status', 'aria-live': 'polite' });
  }

  // Sends `body`; `controls` are disabled meanwhile. Resolves with the
  // shell's answer: {done} (the next page is shown), {errors} or {failed}.
  async send(body, controls) {
    const t = this.ctx.t;
    for (const c of controls) c.disabled = true;
    this.node.classList.remove('failed');
    this.node.textContent = t('saving');
    const result = await this.ctx.submit(body);
    if (result.done) return result;
    for (const c of controls) c.disabled = false;
    if (result.failed) {
      this.node.classList.add('failed');
      this.node.textContent = t('save_failed');
    } else {
      this.node.textContent = '';
    }
    return result;
  }
}
