// Small DOM helpers: every value goes in as text, never as markup.
export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (name === 'class') node.className = value;
    else node.setAttribute(name, value);
  }
  for (const child of children) {
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

// Replaces a table's body with one row per item; `cells(item)` gives the texts.
export function fillTable(table, rows, cells) {
  const body = table.tBodies[0];
  body.replaceChildren(...rows.map((row) => {
    const tr = document.createElement('tr');
    for (const value of cells(row)) {
      const td = document.createElement('td');
      td.textContent = value === null || value === undefined ? '–' : String(value);
      tr.append(td);
    }
    return tr;
  }));
}

// A table built from a header row and body rows (all text).
export function dataTable(caption, header, rows) {
  const table = el('table', {}, el('caption', {}, caption));
  const head = el('tr');
  for (const h of header) head.append(el('th', { scope: 'col' }, h));
  table.append(el('thead', {}, head));
  const body = el('tbody');
  for (const r of rows) {
    const tr = el('tr');
    r.forEach((v, i) => tr.append(i === 0 ? el('th', { scope: 'row' }, v) : el('td', {}, v)));
    body.append(tr);
  }
  table.append(body);
  return table;
}

export function formatNumber(value, digits = 1) {
  if (value === null || value === undefined || Number.isNaN(value)) return '–';
  return Number(value).toFixed(digits);
}
