// Builds the server's rich-text nodes (server/study/rich_text.hpp) with DOM
// nodes only, never HTML: [{kind: 'p'|'h1'|'h2'|'ul'|'ol', inline | items}]
// with inline runs {text, style: 'plain'|'em'|'strong'}. Images are not
// served yet, so they are left out.

function inlineRuns(runs) {
  const fragment = document.createDocumentFragment();
  for (const run of runs ?? []) {
    const text = document.createTextNode(run.text ?? '');
    if (run.style === 'em' || run.style === 'strong') {
      const wrap = document.createElement(run.style);
      wrap.append(text);
      fragment.append(wrap);
    } else {
      fragment.append(text);
    }
  }
  return fragment;
}

// `headingLevel` is the level an "h1" of the text becomes on the page.
export function renderRichText(nodes, headingLevel = 2) {
  const fragment = document.createDocumentFragment();
  for (const node of Array.isArray(nodes) ? nodes : []) {
    if (node.kind === 'h1' || node.kind === 'h2') {
      const level = Math.min(6, headingLevel + (node.kind === 'h2' ? 1 : 0));
      const h = document.createElement(`h${level}`);
      h.append(inlineRuns(node.inline));
      fragment.append(h);
    } else if (node.kind === 'ul' || node.kind === 'ol') {
      const list = document.createElement(node.kind);
      for (const item of node.items ?? []) {
        const li = document.createElement('li');
        li.append(inlineRuns(item));
        list.append(li);
      }
      fragment.append(list);
    } else if (node.kind === 'p') {
      const p = document.createElement('p');
      p.append(inlineRuns(node.inline));
      fragment.append(p);
    }
  }
  return fragment;
}
