// The end of the flow: the completion page and every other outcome
// (declined, screened out, excluded, already taken part, abandoned). The
// View only carries an outcome once the server committed every write, so
// the code is shown and the participant sent on at once: a redirect
// (Prolific, panels) after a short pause to read the code, or MTurk's
// legacy form POST; a link or button is the fallback if nothing happens.
import { el } from './dom.js';
import { richTextBlock, takeTitle } from './rich_text.js';
import { phaseSection } from './page_parts.js';

export const redirectDelayMs = 3000;

function isHttpsUrl(text) {
  try {
    return new URL(text).protocol === 'https:';
  } catch {
    return false;
  }
}

// The code with a Copy button (the clipboard API needs a secure context:
// where it is missing or refused, the code is selected for Ctrl+C instead).
function codeBlock(ctx, code) {
  const shown = el('p', { class: 'code', id: 'completion-code', 'aria-labelledby': 'code-label', text: code });
  const copy = el('button', { type: 'button', class: 'secondary', id: 'copy-code', text: ctx.t('copy_code') });
  const status = el('p', { class: 'copy-status', id: 'copy-status', role: 'status', 'aria-live': 'polite' });
  copy.addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(code);
      status.textContent = ctx.t('code_copied');
    } catch {
      const range = document.createRange();
      range.selectNodeContents(shown);
      window.getSelection()?.removeAllRanges();
      window.getSelection()?.addRange(range);
    }
  });
  return el('div', { class: 'completion-code' },
    el('p', { class: 'code-label', id: 'code-label', text: ctx.t('code_label') }),
    el('div', { class: 'code-line' }, shown, copy), status);
}

function redirect(ctx, target) {
  const link = el('a', { class: 'button primary', id: 'continue-link', href: target.url, text: ctx.t('continue') });
  const notice = el('p', { class: 'redirect-notice', role: 'status', text: ctx.t('redirect_notice') });
  setTimeout(() => window.location.assign(target.url), redirectDelayMs);
  return [notice, link];
}

// MTurk wants a real form POST (not fetch) to its externalSubmit address.
function formPost(ctx, target) {
  const form = el('form', { method: 'POST', action: target.url, id: 'mturk-form', class: 'actions' });
  for (const [name, value] of Object.entries(target.fields ?? {})) {
    form.append(el('input', { type: 'hidden', name, value }));
  }
  form.append(el('button', { type: 'submit', class: 'primary', id: 'mturk-submit', text: ctx.t('mturk_submit') }));
  const notice = el('p', { class: 'redirect-notice', role: 'status', text: ctx.t('redirect_notice') });
  setTimeout(() => form.submit(), redirectDelayMs);
  return [notice, form];
}

export function render(ctx) {
  const result = ctx.phase.outcome ?? {};
  const page = takeTitle(ctx.phase.params?.title, result.page);
  const { section } = phaseSection(ctx, page.title || ctx.view.study?.title);
  section.classList.add(`outcome-${result.kind ?? 'none'}`);
  document.body.dataset.outcome = result.kind ?? 'none';
  section.append(richTextBlock(page.nodes, 'rich-text outcome-page'));
  if (result.code) section.append(codeBlock(ctx, result.code));
  const target = result.target ?? {};
  if (target.kind === 'redirect' && isHttpsUrl(target.url)) section.append(...redirect(ctx, target));
  else if (target.kind === 'form_post' && isHttpsUrl(target.url)) section.append(...formPost(ctx, target));
  ctx.root.append(section);
}
