// consent: the versioned text and two answers. Declining is an answer like
// agreeing; the server stores it and answers with the declined page. The
// page measures the device meanwhile and sends it with the answer; when the
// study's requirements are not met it sends the facts alone, before the
// participant is asked, and the server answers with the requirements page.
import { el } from './dom.js';
import { measureDevice, unmetRequirements } from './device_facts.js';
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
  const device = measureDevice();
  const answer = async (agreeing) => {
    // The measurement takes about a second; the buttons wait with it.
    agree.disabled = true;
    decline.disabled = true;
    line.send({ agree: agreeing, device: await device }, [agree, decline]);
  };
  agree.addEventListener('click', () => answer(true));
  decline.addEventListener('click', () => answer(false));
  if (p.requirements) {
    device.then((facts) => {
      if (unmetRequirements(facts, p.requirements).length > 0) line.send({ device: facts }, [agree, decline]);
    });
  }
  section.append(text, el('div', { class: 'actions' }, agree, decline), line.node);
  ctx.root.append(section);
}
