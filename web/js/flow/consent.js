// consent: the versioned text and two answers. Declining is an answer like
// agreeing; the server stores it and answers with the declined page.
import { el } from './dom.js';
import { richTextBlock, takeTitle } from './rich_text.js';
import { phaseSection, SubmitLine } from './page_parts.js';

export function render(ctx) {
  const p = ctx.phase.params ?? {};
  const page = takeTitle(p.title, p.text);
  const { section } = phaseSection(ctx, page.title || ctx.view.study?.title);
  const text = richTextBlock(page.nodes, 'rich-text consent-text');
  const agree = el('button', { type: 'button', class: 'primary', id: 'consent-agree', text: p.agree_label ?? '' });
  const decline = el('button', { type: 'button', class: 'secondary', id: 'consent-decline', text: p.decline_label ?? '' });
  const line = new SubmitLine(ctx);
  const answer = (agreeing) => line.send({ agree: agreeing }, [agree, decline]);
  agree.addEventListener('click', () => answer(true));
  decline.addEventListener('click', () => answer(false));
  section.append(text, el('div', { class: 'actions' }, agree, decline), line.node);
  ctx.root.append(section);
}
