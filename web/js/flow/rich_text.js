// Renders the server's rich-text nodes (server/study/rich_text.hpp:
// paragraphs, headings, lists, emphasis, images from the study folder) with
// createElement/textContent. A page has one h1, its title (page_parts.js);
// a text's headings sit below it, the text's highest level as h2, the next
// as h3, so the hierarchy never skips a level.
import { el } from './dom.js';

// Study images are served from the study folder at /study/<path>
// (docs/PARTICIPANT_API.md), each path segment encoded.
export function studyFileUrl(src) {
  return `study/${String(src).split('/').map(encodeURIComponent).join('/')}`;
}

const isHeading = (node) => node?.kind === 'h1' || node?.kind === 'h2';
const plainText = (node) => (node?.inline ?? []).map((run) => run.text ?? '').join('');

// Inline runs (plain, *em*, **strong**) as DOM nodes.
export function inline(runs) {
  const frag = document.createDocumentFragment();
  for (const run of runs ?? []) {
    const text = run.text ?? '';
    if (run.style === 'em') frag.append(el('em', { text }));
    else if (run.style === 'strong') frag.append(el('strong', { text }));
    else frag.append(document.createTextNode(text));
  }
  return frag;
}

export function renderRichText(nodes) {
  const list = Array.isArray(nodes) ? nodes : [];
  const top = list.some((n) => n.kind === 'h1') ? 'h1' : 'h2';
  const level = (kind) => (kind === top ? 'h2' : 'h3');
  const frag = document.createDocumentFragment();
  for (const node of list) {
    switch (node.kind) {
      case 'h1':
      case 'h2': frag.append(el(level(node.kind), {}, inline(node.inline))); break;
      case 'ul':
      case 'ol': {
        const items = el(node.kind);
        for (const item of node.items ?? []) items.append(el('li', {}, inline(item)));
        frag.append(items);
        break;
      }
      case 'img':
        frag.append(el('img', { class: 'study-image', src: studyFileUrl(node.src ?? ''), alt: node.alt ?? '' }));
        break;
      default: frag.append(el('p', {}, inline(node.inline)));
    }
  }
  return frag;
}

export function richTextBlock(nodes, className = 'rich-text') {
  const box = el('div', { class: className });
  box.append(renderRichText(nodes));
  return box;
}

// The page's title and the text below it. A text that opens with a heading
// names its own page (it is the more specific title, e.g. "Training: first
// dog" under the phase title "Training"); otherwise the phase's title is
// used. Either way the heading is shown once, as the page's h1.
export function takeTitle(title, nodes) {
  const list = Array.isArray(nodes) ? nodes : [];
  if (isHeading(list[0]) && plainText(list[0]).trim()) {
    return { title: plainText(list[0]), nodes: list.slice(1) };
  }
  return { title: title ?? '', nodes: list };
}
