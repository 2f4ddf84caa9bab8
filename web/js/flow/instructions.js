// instructions: pages of text with Back and Next; Next on the last page
// submits. The page shown survives a reload (the draft keeps its number).
import { el } from './dom.js';
import { loadDraft, saveDraft } from './drafts.js';
import { renderRichText, takeTitle } from './rich_text.js';
import { phaseSection, SubmitLine } from './page_parts.js';

export function render(ctx) {
  const p = ctx.phase.params ?? {};
  const pages = Array.isArray(p.pages) && p.pages.length ? p.pages : [[]];
  const { section, heading } = phaseSection(ctx, p.title ?? '');
  const body = el('div', { class: 'rich-text instructions-page', id: 'instructions-page' });
  const counter = el('p', { class: 'page-counter', id: 'page-counter' });
  const back = el('button', { type: 'button', class: 'secondary', id: 'instructions-back', text: ctx.t('back') });
  const next = el('button', { type: 'button', class: 'primary', id: 'instructions-next' });
  const line = new SubmitLine(ctx);
  let page = Math.min(Math.max(Number(loadDraft(ctx.phase)?.page) || 0, 0), pages.length - 1);

  const show = () => {
    // Each page may name itself by its leading heading (the phase title otherwise).
    const shown = takeTitle(p.title, pages[page]);
    heading.textContent = shown.title;
    body.replaceChildren(renderRichText(shown.nodes));
    counter.textContent = pages.length > 1 ? `${page + 1} / ${pages.length}` : '';
    back.hidden = page === 0;
    next.textContent = page === pages.length - 1 ? ctx.t('continue') : ctx.t('next');
    saveDraft(ctx.phase, { page });
  };
  back.addEventListener('click', () => {
    page = Math.max(page - 1, 0);
    show();
    heading.focus();
  });
  next.addEventListener('click', () => {
    if (page < pages.length - 1) {
      page += 1;
      show();
      heading.focus();
      return;
    }
    line.send({}, [back, next]);
  });
  show();
  section.append(body, counter, el('div', { class: 'actions' }, back, next), line.node);
  ctx.root.append(section);
}
