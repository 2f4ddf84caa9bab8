// Renders the server's rich-text nodes (server/study/rich_text.hpp:
// paragraphs, headings, lists, emphasis, images from the study folder) with
// createElement/textContent. Headings sit one level below the phase title.
import { el } from './dom.js';

// Study images are served from the study folder at /study/<path>
// (docs/PARTICIPANT_API.md), each path segment encoded.
export function studyFileUrl(src) {
  return `study/${String(src).split('/').map(encodeURIComponent).join('/')}`;
}

function inline(runs) {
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
  const frag = document.createDocumentFragment();
  for (const node of Array.isArray(nodes) ? nodes : []) {
    switch (node.kind) {
      case 'h1': frag.append(el('h3', {}, inline(node.inline))); break;
      case 'h2': frag.append(el('h4', {}, inline(node.inline))); break;
      case 'ul':
      case 'ol': {
        const list = el(node.kind);
        for (const item of node.items ?? []) list.append(el('li', {}, inline(item)));
        frag.append(list);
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

// A page without a title of its own takes its text's leading heading as the
// title (so there is always exactly one h2, and no empty heading).
export function takeTitle(title, nodes) {
  const list = Array.isArray(nodes) ? nodes : [];
  if (title) return { title, nodes: list };
  const first = list[0];
  if (first && (first.kind === 'h1' || first.kind === 'h2')) {
    return { title: (first.inline ?? []).map((run) => run.text ?? '').join(''), nodes: list.slice(1) };
  }
  return { title: '', nodes: list };
}
