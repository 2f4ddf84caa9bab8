// One builder per survey item type (docs/STUDY_FORMAT.md, survey). Each
// returns {id, node, read(), restore(answer, other), focus(), showError(text)}:
// read() gives {value, other} as the server expects them (likert "1".."n",
// single a value, multiple a list, number a whole number, text a string;
// null when unanswered). Radio groups and checkboxes sit in a fieldset whose
// legend is the question, so the keyboard (Tab, arrows, Space) does it all.
import { el, domId } from './dom.js';

function frame(item, t, grouped) {
  const base = domId('item', item.id);
  const error = el('p', { class: 'field-error', id: `${base}-error`, hidden: true });
  const questionText = [item.label ?? ''];
  const optional = item.required === false ? el('span', { class: 'optional', text: ` ${t('optional')}` }) : null;
  const node = grouped
    ? el('fieldset', { class: `survey-item item-${item.type}`, id: base, 'aria-describedby': `${base}-error` },
      el('legend', { class: 'question' }, ...questionText, optional))
    : el('div', { class: `survey-item item-${item.type}`, id: base });
  const showError = (text) => {
    error.textContent = text ?? '';
    error.hidden = !text;
    node.classList.toggle('invalid', Boolean(text));
    for (const input of node.querySelectorAll('input, textarea')) {
      if (text) input.setAttribute('aria-invalid', 'true');
      else input.removeAttribute('aria-invalid');
    }
  };
  return { base, node, error, optional, showError };
}

function choiceList(item, f, kind, options, onChange) {
  const list = el('div', { class: `choices choices-${kind}` });
  const inputs = [];
  options.forEach((option, i) => {
    const id = `${f.base}-${i}`;
    const input = el('input', { type: kind, id, name: f.base, value: option.value });
    input.addEventListener('change', onChange);
    inputs.push(input);
    list.append(el('div', { class: 'choice' }, input, el('label', { for: id, text: option.label })));
  });
  return { list, inputs };
}

// The "Other (text)" field: shown, and in the tab order, only while the
// "other" choice is picked (its text is stored only with that choice).
function otherField(item, f, t, otherInput) {
  const id = `${f.base}-other-text`;
  const text = el('input', { type: 'text', id, class: 'other-text', maxlength: '500', autocomplete: 'off' });
  const box = el('div', { class: 'other-box' }, el('label', { for: id, text: t('other_text_label') }), text);
  const sync = () => { box.hidden = !otherInput.checked; };
  return { text, box, sync };
}

function choiceItem(item, t, onChange, kind) {
  const f = frame(item, t, true);
  const options = [...(item.options ?? [])];
  if (item.other) options.push({ value: 'other', label: item.other.label ?? '' });
  let other = null;
  const { list, inputs } = choiceList(item, f, kind, options, () => {
    other?.sync();
    onChange();
  });
  // An exclusive option ("None of these") clears the others and the others
  // clear it, so a checkbox answer never holds both.
  if (kind === 'checkbox') {
    options.forEach((option, i) => {
      inputs[i].addEventListener('change', () => {
        if (!inputs[i].checked) return;
        inputs.forEach((input, j) => {
          if (j !== i && (option.exclusive || options[j].exclusive)) input.checked = false;
        });
        other?.sync();
        onChange(); // the draft keeps the answer as it now stands
      });
    });
  }
  f.node.append(list);
  if (item.other) {
    other = otherField(item, f, t, inputs[inputs.length - 1]);
    f.node.append(other.box);
    other.sync();
  }
  f.node.append(f.error);
  return {
    id: item.id,
    node: f.node,
    showError: f.showError,
    focus: () => (other && other.text.getAttribute('aria-invalid') === 'true' && !other.box.hidden
      ? other.text : (inputs.find((i) => i.checked) ?? inputs[0]))?.focus(),
    textInputs: other ? [other.text] : [],
    read: () => {
      const chosen = inputs.filter((i) => i.checked).map((i) => i.value);
      const value = kind === 'radio' ? (chosen[0] ?? null) : (chosen.length ? chosen : null);
      const withOther = other && chosen.includes('other');
      return { value, other: withOther ? other.text.value.trim() : '' };
    },
    restore: (value, otherText) => {
      const wanted = new Set(Array.isArray(value) ? value : [value]);
      for (const input of inputs) input.checked = wanted.has(input.value);
      if (other && typeof otherText === 'string') other.text.value = otherText;
      other?.sync();
    },
  };
}

function likertItem(item, t, onChange) {
  const points = (item.points ?? []).map((label, i) => ({ value: String(i + 1), label }));
  const built = choiceItem({ ...item, options: points, other: undefined }, t, onChange, 'radio');
  built.node.querySelector('.choices').classList.add('likert-scale');
  built.node.querySelector('.choices').style.setProperty('--points', String(points.length));
  return built;
}

function textualItem(item, t, onChange, kind) {
  const f = frame(item, t, false);
  const id = `${f.base}-input`;
  const label = el('label', { for: id, class: 'question' }, item.label ?? '', f.optional);
  let input;
  if (kind === 'long_text') {
    input = el('textarea', { id, rows: '5', maxlength: String(item.max_length ?? 5000) });
  } else if (kind === 'number') {
    // Text with a numeric keyboard: the page can then tell "empty" from "not a number".
    input = el('input', { type: 'text', id, inputmode: 'numeric', autocomplete: 'off', class: 'number-input' });
  } else {
    input = el('input', { type: 'text', id, maxlength: String(item.max_length ?? 200), autocomplete: 'off' });
  }
  input.setAttribute('aria-describedby', f.error.id);
  input.addEventListener('input', onChange);
  f.node.append(label, input, f.error);
  return {
    id: item.id,
    node: f.node,
    showError: f.showError,
    focus: () => input.focus(),
    textInputs: kind === 'number' ? [] : [input],
    read: () => {
      const raw = input.value.trim();
      if (raw === '') return { value: null, other: '' };
      if (kind === 'number') return { value: /^-?\d+$/.test(raw) ? Number(raw) : raw, other: '' };
      return { value: input.value, other: '' };
    },
    restore: (value) => {
      if (value !== null && value !== undefined) input.value = String(value);
    },
  };
}

export function buildItem(item, t, onChange) {
  switch (item.type) {
    case 'likert': return likertItem(item, t, onChange);
    case 'single': return choiceItem(item, t, onChange, 'radio');
    case 'multiple': return choiceItem(item, t, onChange, 'checkbox');
    case 'number': return textualItem(item, t, onChange, 'number');
    case 'long_text': return textualItem(item, t, onChange, 'long_text');
    default: return textualItem(item, t, onChange, 'short_text');
  }
}

// Whether an item is asked, given the answers so far: an item with
// `show_if: {item, any_of}` is asked only while that earlier item's answer
// (a value, or one of a list's) is one of `any_of`.
export function isAsked(item, valueOf) {
  const rule = item.show_if;
  if (!rule) return true;
  const value = valueOf(rule.item);
  const given = Array.isArray(value) ? value : [value];
  return given.some((v) => v !== null && (rule.any_of ?? []).includes(v));
}

// The page's own check, the same rules as the server's (server/flow/submission.cpp).
export function checkItem(item, answer, t, fill) {
  const { value, other } = answer;
  const required = item.required !== false;
  if (item.type === 'number' && value !== null) {
    const ok = Number.isInteger(value) && value >= (item.min ?? 0) && value <= (item.max ?? 0);
    if (!ok) return fill(t('number_range'), { min: item.min ?? 0, max: item.max ?? 0 });
  }
  if ((item.type === 'short_text' || item.type === 'long_text') && typeof value === 'string') {
    const max = item.max_length ?? (item.type === 'short_text' ? 200 : 5000);
    if (new TextEncoder().encode(value).length > max) return fill(t('too_long'), { max });
  }
  const picked = Array.isArray(value) ? value : [value];
  const exclusive = (item.options ?? []).find((o) => o.exclusive && picked.includes(o.value));
  if (exclusive && picked.length > 1) return fill(t('exclusive_choice'), { option: exclusive.label ?? '' });
  if (item.other && picked.includes('other') && !other) return t('required');
  if (required && (value === null || (typeof value === 'string' && value.trim() === ''))) {
    return item.type === 'likert' || item.type === 'single' ? t('choose_one') : t('required');
  }
  return null;
}
