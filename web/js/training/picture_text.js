// What the game picture shows, in words: the canvas's accessible name (a
// role="img" needs one that says what it shows, not "the game"). Updated
// with every step; not announced by itself, so a screen reader hears it
// when it reads the picture. All words come from the block's labels, with
// the English defaults below.
import { fill } from '../flow/dom.js';

export const PICTURE_WORDS = {
  picture_agent: 'The dog is in the {room} room, facing {direction}.',
  picture_doorway: 'The dog is in the doorway between the {room} and the {other} room, facing {direction}.',
  picture_object: 'The {colour} {shape} is in the {room} room.',
  picture_object_doorway: 'The {colour} {shape} is in a doorway.',
  colour_red: 'red', colour_green: 'green', colour_blue: 'blue', colour_yellow: 'yellow', colour_magenta: 'purple',
  shape_chair: 'chair', shape_bag: 'bag',
  facing_north: 'up', facing_south: 'down', facing_east: 'right', facing_west: 'left',
  picture_chase: 'The {agent} is in the middle of the field. A {object} is coming in at the {edge} edge.',
  edge_north: 'top', edge_south: 'bottom', edge_east: 'right', edge_west: 'left',
  sprite_dog: 'dog', sprite_rat: 'rat', sprite_robot: 'robot', sprite_battery: 'battery',
  sprite_snake: 'snake', sprite_bird: 'bird', sprite_arrow: 'arrow', sprite_square: 'square',
  picture_sokoban: 'The maze. The agent is in row {agent_row}, column {agent_column}; the box in row {box_row}, column {box_column}; the goal in row {goal_row}, column {goal_column}.',
  picture_sokoban_won: 'The maze. The box is on the goal, in row {goal_row}, column {goal_column}.',
};

const word = (words, key, fallback) => words[key] ?? PICTURE_WORDS[key] ?? fallback;

function cleanup(environment, state, words) {
  const inside = (r, x, y) => x >= r.left && x <= r.right && y >= r.bottom && y <= r.top;
  const interior = (r, x, y) => x > r.left && x < r.right && y > r.bottom && y < r.top;
  const colour = (c) => word(words, `colour_${c}`, c);
  const rooms = environment.rooms ?? [];
  const where = ({ x, y }) => {
    const room = rooms.find((r) => interior(r, x, y));
    if (room) return { room: colour(room.color) };
    const both = rooms.filter((r) => inside(r, x, y));
    return { room: colour(both[0]?.color ?? ''), other: colour(both[1]?.color ?? ''), doorway: true };
  };
  const parts = [];
  const agent = state.agent ?? {};
  const at = where(agent);
  const direction = word(words, `facing_${agent.direction}`, agent.direction ?? '');
  parts.push(fill(word(words, at.doorway ? 'picture_doorway' : 'picture_agent', ''), { ...at, direction }));
  (state.blocks ?? []).forEach((position, i) => {
    const block = environment.blocks?.[i] ?? {};
    const place = where(position);
    const template = place.doorway ? 'picture_object_doorway' : 'picture_object';
    parts.push(fill(word(words, template, ''), {
      colour: colour(block.color), shape: word(words, `shape_${block.shape}`, block.shape ?? ''), room: place.room,
    }));
  });
  return parts.join(' ');
}

function chase(environment, state, words) {
  const [agent, object] = String(environment.sprites ?? 'dog_rat').split('_');
  const edge = state.arrival?.edge;
  return fill(word(words, 'picture_chase', ''), {
    agent: word(words, `sprite_${agent}`, agent), object: word(words, `sprite_${object}`, object),
    edge: word(words, `edge_${edge}`, edge ?? ''),
  });
}

export function sokobanText(environment, state, words) {
  const goal = environment.goal ?? {};
  const cells = { goal_row: goal.y, goal_column: goal.x };
  if (state.box?.x === goal.x && state.box?.y === goal.y) return fill(word(words, 'picture_sokoban_won', ''), cells);
  return fill(word(words, 'picture_sokoban', ''), {
    ...cells, agent_row: state.agent?.y, agent_column: state.agent?.x, box_row: state.box?.y, box_column: state.box?.x,
  });
}

export function pictureText(domain, environment, state, words = {}) {
  if (!state || !environment) return '';
  if (domain === 'chase') return chase(environment, state, words);
  if (domain === 'sokoban') return sokobanText(environment, state, words);
  return cleanup(environment, state, words);
}
