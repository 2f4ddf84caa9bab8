// prompt: one free-text question after a block (the agent's name is filled
// in by the server). Draft, time on page and paste events as in surveys.
import { el, fill } from './dom.js';
import { loadDraft, saveDraft } from './drafts.js';
import { PageTimer } from './page_timer.js';
import { phaseSection, SubmitLine } from './page_parts.js';

export function render(ctx) {
  const p = ctx.phase.params ?? {};
  const draft = loadDraft(ctx.phase) ?? {};
  const timer = new PageTimer(draft);
  const max = p.max_length ?? 5000;
  const { section } = phaseSection(ctx, p.title ?? '');
  const form = el('form', { class: 'prompt', id: 'prompt-form', novalidate: true });
  const error = el('p', { class: 'field-error', id: 'prompt-error', hidden: true });
  const input = el('textarea', { id: 'prompt-text', rows: '8', maxlength: String(max), 'aria-describedby': 'prompt-error' });
  const optional = p.required === false ? el('span', { class: 'optional', text: ` ${ctx.t('optional')}` }) : null;
  const label = el('label', { for: 'prompt-text', class: 'question' }, p.question ?? '', optional);
  if (typeof draft.text === 'string') input.value = draft.text;
  const keep = () => saveDraft(ctx.phase, { text: input.value, elapsed_ms: timer.elapsedMs(), paste_events: timer.pastes });
  input.addEventListener('input', keep);
  timer.watchPastes(input, 'text', keep);
  const submit = el('button', { type: 'submit', class: 'primary', id: 'prompt-submit', text: ctx.t('continue') });
  const line = new SubmitLine(ctx);

  const showError = (text) => {
    error.textContent = text ?? '';
    error.hidden = !text;
    if (text) {
      input.setAttribute('aria-invalid', 'true');
      input.focus();
    } else {
      input.removeAttribute('aria-invalid');
    }
  };

  form.addEventListener('submit', async (event) => {
    event.preventDefault();
    const text = input.value;
    if (p.required !== false && text.trim() === '') return showError(ctx.t('required'));
    if (new TextEncoder().encode(text).length > max) return showError(fill(ctx.t('too_long'), { max }));
    showError(null);
    keep();
    const result = await line.send({ text, ...timer.fields() }, [submit]);
    if (result.errors) showError(result.errors.map((e) => e.message).join(' '));
    return undefined;
  });
  form.append(el('div', { class: 'survey-item' }, label, input, error), el('div', { class: 'actions' }, submit), line.node);
  section.append(form);
  ctx.root.append(section);
}
