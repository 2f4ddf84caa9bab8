// survey: the items of one page, checked on the page (errors stated in text
// next to the item and in a summary at the top) and again on the server
// (its 422 errors are shown the same way). Answers given so far are kept in
// the tab's draft, so a reload shows them again; time on page and paste
// events on free text go with the answers.
import { el, fill } from './dom.js';
import { loadDraft, saveDraft } from './drafts.js';
import { PageTimer } from './page_timer.js';
import { richTextBlock, takeTitle } from './rich_text.js';
import { phaseSection, SubmitLine } from './page_parts.js';
import { buildItem, checkItem, isAsked } from './survey_items.js';

function errorSummary(ctx) {
  const list = el('ul');
  const box = el('div', { class: 'error-summary', id: 'error-summary', tabindex: '-1', hidden: true },
    el('h2', { text: ctx.t('errors_heading') }), list);
  return {
    box,
    show(problems) {
      list.replaceChildren();
      for (const { built, label, message } of problems) {
        // The question links to its item; the message follows on its own line.
        const link = el('a', { href: `#${built.node.id}`, text: label || message });
        link.addEventListener('click', (event) => {
          event.preventDefault();
          built.focus();
        });
        list.append(el('li', {}, link, label ? el('span', { class: 'summary-message', text: message }) : null));
      }
      box.hidden = problems.length === 0;
      if (problems.length) box.focus();
    },
  };
}

export function render(ctx) {
  const p = ctx.phase.params ?? {};
  const items = Array.isArray(p.items) ? p.items : [];
  const draft = loadDraft(ctx.phase) ?? {};
  const timer = new PageTimer(draft);
  const intro = takeTitle(p.title, p.intro);
  const { section } = phaseSection(ctx, intro.title);
  if (intro.nodes.length) section.append(richTextBlock(intro.nodes, 'rich-text survey-intro'));
  const summary = errorSummary(ctx);
  const form = el('form', { class: 'survey', id: 'survey-form', novalidate: true });
  const built = [];

  // An item with show_if is asked (shown, checked, sent) only while the
  // earlier answer it depends on allows it.
  const valueOf = (id) => {
    const b = built.find((x) => x.id === id);
    return b && b.asked ? b.read().value : null;
  };
  const updateAsked = () => {
    for (const b of built) {
      b.asked = isAsked(b.item, valueOf);
      b.node.hidden = !b.asked;
    }
  };
  const answers = () => {
    const out = { answers: {}, other: {} };
    for (const b of built) {
      if (!b.asked) continue;
      const { value, other } = b.read();
      if (value !== null) out.answers[b.id] = value;
      if (other) out.other[b.id] = other;
    }
    return out;
  };
  const keep = () => {
    updateAsked();
    saveDraft(ctx.phase, { ...answers(), elapsed_ms: timer.elapsedMs(), paste_events: timer.pastes });
  };

  for (const item of items) {
    const b = buildItem(item, ctx.t, keep);
    b.item = item;
    b.asked = true;
    b.label = item.label ?? '';
    b.restore(draft.answers?.[item.id] ?? null, draft.other?.[item.id]);
    for (const input of b.textInputs) timer.watchPastes(input, item.id, keep);
    built.push(b);
    form.append(b.node);
  }
  updateAsked();
  const submit = el('button', { type: 'submit', class: 'primary', id: 'survey-submit', text: ctx.t('continue') });
  const line = new SubmitLine(ctx);
  form.append(el('div', { class: 'actions' }, submit), line.node);

  const showProblems = (problems) => {
    const byId = new Map(problems.map((x) => [x.built.id, x.message]));
    for (const b of built) b.showError(byId.get(b.id) ?? null);
    summary.show(problems);
  };

  form.addEventListener('submit', async (event) => {
    event.preventDefault();
    const given = answers();
    const problems = [];
    items.forEach((item, i) => {
      if (!built[i].asked) return;
      const message = checkItem(item, built[i].read(), ctx.t, fill);
      if (message) problems.push({ built: built[i], label: built[i].label, message });
    });
    showProblems(problems);
    if (problems.length) return;
    keep();
    const result = await line.send({ ...given, ...timer.fields() }, [submit]);
    if (result.errors) {
      const known = result.errors.map((e) => ({
        built: built.find((b) => b.id === e.item) ?? { id: '', node: section, focus: () => submit.focus() },
        label: built.find((b) => b.id === e.item)?.label ?? '',
        message: e.message ?? '',
      }));
      showProblems(known);
    }
  });

  section.append(summary.box, form);
  ctx.root.append(section);
}
