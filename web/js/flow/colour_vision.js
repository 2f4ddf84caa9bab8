// colour_vision: the server's plates (drawn here from their dot data) with
// the answers in the order the server gave, "nothing / can't tell"
// included, then one swatch per task colour to name. The pass decision is
// the server's; failing answers with the screened-out page.
import { el, fill, domId } from './dom.js';
import { loadDraft, saveDraft } from './drafts.js';
import { richTextBlock, takeTitle } from './rich_text.js';
import { phaseSection, SubmitLine } from './page_parts.js';
import { drawPlate } from './plates.js';

function plateLabel(template, n, count, t) {
  const text = String(template ?? '');
  return text.includes('{n}') ? fill(text, { n, count }) : `${text} ${fill(t('plate_of'), { n, count })}`.trim();
}

function question(id, legend, visual, choices, labelOf, chosen, onChange) {
  const base = domId('cv', id);
  const error = el('p', { class: 'field-error', id: `${base}-error`, hidden: true });
  const set = el('fieldset', { class: 'survey-item colour-item', id: base, 'aria-describedby': error.id },
    el('legend', { class: 'question', text: legend }));
  const list = el('div', { class: 'choices choices-radio colour-choices' });
  const inputs = choices.map((choice, i) => {
    const inputId = `${base}-${i}`;
    const input = el('input', { type: 'radio', id: inputId, name: base, value: choice });
    input.checked = chosen === choice;
    input.addEventListener('change', onChange);
    list.append(el('div', { class: 'choice' }, input, el('label', { for: inputId, text: labelOf(choice) })));
    return input;
  });
  set.append(el('div', { class: 'colour-row' }, visual, list), error);
  return {
    id,
    node: set,
    value: () => inputs.find((i) => i.checked)?.value ?? null,
    focus: () => (inputs.find((i) => i.checked) ?? inputs[0]).focus(),
    showError: (text) => {
      error.textContent = text ?? '';
      error.hidden = !text;
    },
  };
}

export function render(ctx) {
  const p = ctx.phase.params ?? {};
  const plates = p.plates?.plates ?? [];
  const swatches = p.plates?.swatches ?? [];
  const colourNames = new Map((p.task_colours ?? []).map((c) => [c.value, c.label]));
  const draft = loadDraft(ctx.phase) ?? {};
  const intro = takeTitle(p.title, p.intro);
  const { section } = phaseSection(ctx, intro.title);
  if (intro.nodes.length) section.append(richTextBlock(intro.nodes, 'rich-text'));
  const form = el('form', { class: 'survey colour-vision', id: 'colour-form', novalidate: true });
  const questions = [];
  const keep = () => saveDraft(ctx.phase, { answers: Object.fromEntries(questions.map((q) => [q.id, q.value()])) });
  const nothing = (label) => (choice) => (choice === 'nothing' ? p.nothing_label ?? '' : label(choice));

  plates.forEach((plate, i) => {
    const name = plateLabel(p.plate_label, i + 1, plates.length, ctx.t);
    // 440 CSS px on wide screens (smaller ones scale it down), drawn at the
    // screen's pixel ratio so the dots stay round and sharp.
    const side = String(Math.round(440 * Math.min(2, Math.max(1, window.devicePixelRatio || 1))));
    const canvas = el('canvas', { class: 'plate', width: side, height: side, role: 'img', 'aria-label': name });
    drawPlate(canvas, plate);
    const q = question(plate.id, `${name}: ${p.plate_question ?? ''}`, canvas, plate.choices ?? [],
      nothing((c) => c), draft.answers?.[plate.id], keep);
    questions.push(q);
    form.append(q.node);
  });
  swatches.forEach((swatch, i) => {
    // Named by its place, not its colour: naming the colour would answer the
    // question for anyone reading the name (WCAG 1.1.1's exception for tests).
    const box = el('div', { class: 'swatch', role: 'img',
      'aria-label': fill(ctx.t('swatch_name'), { n: i + 1, count: swatches.length }) });
    box.style.setProperty('--swatch', /^#[0-9a-f]{6}$/i.test(swatch.rgb ?? '') ? swatch.rgb : '#000000');
    const q = question(swatch.id, `${p.colour_question ?? ''} (${i + 1}/${swatches.length})`, box, swatch.choices ?? [],
      nothing((c) => colourNames.get(c) ?? c), draft.answers?.[swatch.id], keep);
    questions.push(q);
    form.append(q.node);
  });

  const submit = el('button', { type: 'submit', class: 'primary', id: 'colour-submit', text: ctx.t('continue') });
  const line = new SubmitLine(ctx);
  form.append(el('div', { class: 'actions' }, submit), line.node);
  const show = (errors) => {
    for (const q of questions) q.showError(errors.get(q.id) ?? null);
    const first = questions.find((q) => errors.has(q.id));
    first?.focus();
  };
  form.addEventListener('submit', async (event) => {
    event.preventDefault();
    const missing = new Map(questions.filter((q) => q.value() === null).map((q) => [q.id, ctx.t('choose_one')]));
    show(missing);
    if (missing.size) return;
    const answers = Object.fromEntries(questions.map((q) => [q.id, q.value()]));
    const result = await line.send({ answers }, [submit]);
    if (result.errors) show(new Map(result.errors.map((e) => [e.item, e.message])));
  });
  section.append(form);
  ctx.root.append(section);
}
