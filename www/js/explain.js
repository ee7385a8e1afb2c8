// "Explain a move": one ant of the last iteration, one move at a time, with the numbers the
// Rust colony used to choose it (`Planner.explainMove` / `explainAt` replay the ant through
// the colony's own walk, in the board's worker or on the page's thread: `world.colonyCall`;
// nothing is recomputed here). The panel lists every candidate with
// its factors and probability, draws the roulette wheel with the number drawn, shows the
// formula with today's values, and walks the ant on with "Next move"; the board shows the
// ant's path so far and its candidates.

const SUPERSCRIPT = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };

/** A number for people: `d` significant digits, and `2.65 × 10⁻¹⁰` rather than `2.646e-10`. */
const fmt = (v, d = 4) => {
  if (v == null) return '–';
  const x = Number(v);
  if (x !== 0 && (Math.abs(x) < 1e-3 || Math.abs(x) >= 1e6)) {
    const [m, e] = x.toExponential(Math.min(d, 3) - 1).split('e');
    return `${m} × 10${String(Number(e)).replace(/[-\d]/g, (c) => SUPERSCRIPT[c])}`;
  }
  return x.toPrecision(d);
};
const MATHML = 'http://www.w3.org/1998/Math/MathML';

/** A MathML element from Rust's tree (`[tag, ...children]`, a text a string). */
function mathElement([tag, ...kids]) {
  const e = document.createElementNS(MATHML, tag);
  e.append(...kids.map((k) => (typeof k === 'string' ? document.createTextNode(k) : mathElement(k))));
  return e;
}

const KIND_TEXT = {
  step: 'a roulette-wheel choice among its allowed neighbours',
  backtrack: 'a dead end: no allowed neighbour, so it steps back one cell (the dead cell stays taboo)',
  arrived: 'it reached the goal: its walk ends here',
  outOfMoves: 'it used its whole move budget: its walk ends here, lost',
  deadEnd: 'a dead end where it cannot go on: its walk ends here, lost',
};

export class ExplainPanel {
  /**
   * `world`: the page's session; `panel`: the `explain-panel` section; `onChange`: called
   * after the shown move changes (the page redraws).
   */
  constructor(world, panel, onChange) {
    this.world = world;
    this.panel = panel;
    this.onChange = onChange;
    this.move = null;
    this.board = null;
    /** Called with a refusal of "Next move" (the page shows it). */
    this.onError = () => {};
    this.build();
  }

  build() {
    const p = this.panel;
    p.replaceChildren();
    const el = (tag, props = {}, ...kids) => {
      const e = document.createElement(tag);
      Object.assign(e, props);
      e.append(...kids);
      return e;
    };
    this.title = el('h2', { id: 'explain-title' }, 'Explain a move');
    this.what = el('p', { id: 'explain-what' });
    this.formula = el('div', { id: 'explain-formula', className: 'formula' });
    this.terms = el('dl', { id: 'explain-terms', className: 'terms' });
    // What the numbers alone would not say (from Rust, `explain::notes`): a factor tiny on
    // every candidate because of its exponent, a cell where every allowed step turns.
    this.notes = el('ul', { id: 'explain-notes', className: 'notes' });
    this.notes.dataset.testid = 'explain-notes';
    this.rows = el('tbody', { id: 'explain-rows' });
    this.rows.dataset.testid = 'explain-rows';
    const head = el('tr', {}, ...['Cell (x, y)', 'Step cost', 'Pheromone τ^α', 'Heuristic η^β', 'Turn term', 'Weight τ^α·η^β', 'Chance p(i→j)'].map((t) => el('th', { scope: 'col' }, t)));
    head.children[4].title = 'The turn term inside η (the turn-aware heuristic only), and in brackets the step\'s own heading change against the way the ant came in.';
    head.children[1].title = 'What the step adds to the path: its length (1, or √2 for a diagonal) times the terrain cost of the cell it enters (1 on plain ground).';
    this.table = el('table', { className: 'explain-table' }, el('thead', {}, head), this.rows);
    this.wheel = el('div', { id: 'explain-wheel', className: 'wheel', role: 'img' });
    this.wheel.dataset.testid = 'explain-wheel';
    this.drawText = el('p', { id: 'explain-draw' });
    this.next = el('button', { type: 'button', id: 'explain-next', textContent: 'Next move' });
    this.next.dataset.testid = 'explain-next';
    this.close = el('button', { type: 'button', id: 'explain-close', textContent: 'Close' });
    this.close.dataset.testid = 'explain-close';
    this.next.addEventListener('click', () => this.step());
    this.close.addEventListener('click', () => this.hide());
    p.append(this.title, this.what, this.notes, this.table, this.wheel, this.drawText, this.formula, el('p', { className: 'muted' }, 'where'), this.terms, el('div', { className: 'buttons' }, this.next, this.close));
  }

  get open() { return !this.panel.hidden; }

  /** Shows move `index` of ant `ant` on board `board` (a board name). Rejects with Rust's refusal. */
  async show(board, ant, index) {
    await this.asking(async () => {
      const m = await this.world.colonyCall(board, 'explainMove', ant, index, board);
      const f = await this.world.colonyCall(board, 'explainFormula', board);
      this.board = board;
      this.move = m;
      this.render(f);
    });
  }

  /**
   * `f()` with the panel marked busy (`data-busy`) meanwhile: the colony answers from its
   * worker a moment later (tests wait for the mark to go).
   */
  async asking(f) {
    this.panel.dataset.busy = 'true';
    try {
      return await f();
    } finally {
      delete this.panel.dataset.busy;
    }
  }

  /**
   * Shows the move an ant made at cell (x, y) of `board`: the first ant of the last iteration
   * whose walk passed there. Resolves to false when no ant did.
   */
  showAt(board, x, y) {
    return this.asking(() => this.explainCell(board, x, y));
  }

  /** `showAt` without the busy mark. */
  async explainCell(board, x, y) {
    const { cells, offsets } = this.world.views[board].antPaths();
    const i = y * this.world.width() + x;
    for (let a = 0; a + 1 < offsets.length; a++) {
      for (let k = offsets[a]; k < offsets[a + 1]; k++) {
        if (cells[k] === i) {
          const m = await this.world.colonyCall(board, 'explainAt', a, x, y, board);
          if (!m) return false;
          const f = await this.world.colonyCall(board, 'explainFormula', board);
          this.board = board;
          this.move = m;
          this.render(f);
          return true;
        }
      }
    }
    return false;
  }

  /** The ant's next move (the walk replayed one move further). */
  step() {
    const m = this.move;
    if (!m || m.last) return;
    this.show(this.board, m.ant, m.index + 1).catch((e) => this.onError(e));
  }

  hide() {
    this.panel.hidden = true;
    this.move = null;
    this.onChange();
  }

  /** Shows `this.move`, with `f` its board's formula (`explainFormula`). */
  render(f) {
    const m = this.move;
    // The iteration and map the shown ants belong to: the page closes the panel when they change.
    this.shownAt = this.world.iteration();
    this.generation = this.world.mapGeneration;
    this.panel.hidden = false;
    this.panel.dataset.board = this.board;
    this.panel.dataset.ant = String(m.ant);
    this.panel.dataset.move = String(m.index);
    this.panel.dataset.kind = m.kind;
    this.title.textContent = `Explain a move: ${this.board === 'aco' ? 'classic ACO' : 'JPIACO'}, ant ${m.ant + 1}, move ${m.index + 1}`;
    this.what.textContent = `At cell (${m.x}, ${m.y}): ${KIND_TEXT[m.kind] || m.kind}.`;
    // Typeset by the browser (MathML trees from Rust, `colony::mathml`, with today's values).
    this.formula.replaceChildren(...f.mathml.map((m) => {
      const e = mathElement(m);
      e.setAttribute('display', 'block');
      return e;
    }));
    this.formula.dataset.text = f.text;
    // Where: every term of the formula in words (from Rust, with the formula), each in the
    // formula's notation.
    this.terms.replaceChildren(...f.terms.flatMap(({ term, mathml, meaning }) => {
      const dt = document.createElement('dt');
      dt.dataset.term = term;
      if (mathml) dt.append(mathElement(mathml));
      else dt.textContent = term;
      const dd = document.createElement('dd');
      dd.textContent = meaning;
      return [dt, dd];
    }));
    const rows = (m.candidates || []).map((c) => {
      const tr = document.createElement('tr');
      tr.dataset.testid = 'explain-candidate';
      tr.dataset.x = String(c.x);
      tr.dataset.y = String(c.y);
      tr.dataset.p = String(c.p);
      tr.dataset.cost = String(c.cost);
      tr.dataset.stepCost = String(c.stepCost);
      if (c.picked) {
        tr.dataset.picked = 'true';
        tr.className = 'picked';
      }
      const turned = c.headingChange == null ? '' : ` (${c.headingChange * 45}°)`;
      const turn = c.turn == null ? `–${turned}` : `${c.turn}${turned}`;
      tr.dataset.turn = c.turn == null ? '' : String(c.turn);
      const stepCost = c.cost > 1 ? `${c.stepCost.toFixed(2)} (×${c.cost})` : c.stepCost.toFixed(2);
      for (const v of [`(${c.x}, ${c.y})${c.picked ? ' ← picked' : ''}`, stepCost, fmt(c.tauAlpha), fmt(c.etaBeta), turn, fmt(c.weight), c.p.toFixed(4)]) {
        const td = document.createElement('td');
        td.textContent = v;
        tr.append(td);
      }
      return tr;
    });
    this.rows.replaceChildren(...rows);
    this.notes.replaceChildren(...(m.notes || []).map((n) => Object.assign(document.createElement('li'), { textContent: n })));
    this.notes.hidden = !this.notes.children.length;
    this.table.hidden = !rows.length;
    // The roulette wheel as a bar: one slice per candidate, as wide as its probability, and
    // a mark where the number drawn fell.
    this.wheel.replaceChildren();
    this.wheel.hidden = !m.draw;
    if (m.draw) {
      for (const c of m.candidates) {
        const slice = document.createElement('span');
        slice.className = c.picked ? 'slice picked' : 'slice';
        slice.style.flexGrow = String(c.p);
        slice.title = `(${c.x}, ${c.y}): p = ${c.p.toFixed(4)}`;
        this.wheel.append(slice);
      }
      const mark = document.createElement('i');
      mark.className = 'mark';
      mark.style.left = `${(m.draw.r * 100).toFixed(2)}%`;
      this.wheel.append(mark);
      this.wheel.setAttribute('aria-label', `roulette wheel: the number drawn, ${m.draw.r.toFixed(4)}, falls in the slice of (${m.next % this.world.width()}, ${Math.floor(m.next / this.world.width())})`);
      this.drawText.textContent = `Number drawn r = ${m.draw.r.toFixed(4)} (r × total = ${fmt(m.draw.target)} of ${fmt(m.draw.total)}): it falls in the slice of (${m.next % this.world.width()}, ${Math.floor(m.next / this.world.width())}), the ant's next cell.`;
    } else {
      this.drawText.textContent = m.kind === 'backtrack' ? `It steps back to (${m.next % this.world.width()}, ${Math.floor(m.next / this.world.width())}).` : '';
    }
    // Unavailable, not disabled, so the focus stays on it after the walk's last move.
    this.next.setAttribute('aria-disabled', String(!!m.last));
    this.onChange();
  }

  /** Draws the ant's path so far and its candidates on `board` (a render.js Board). */
  overlay(board) {
    const m = this.move;
    if (!m || !this.open) return;
    const ctx = board.ctx;
    ctx.lineWidth = Math.max(2, board.cell * 0.35);
    board.polyline(Array.from(m.path), '#e8590c', []);
    ctx.fillStyle = '#e8590c';
    board.dot(m.cell, 0.4);
    for (const c of m.candidates || []) {
      ctx.fillStyle = c.picked ? '#e8590c' : 'rgba(232, 89, 12, 0.45)';
      board.dot(c.cell, 0.18 + 0.3 * Math.sqrt(c.p));
    }
  }
}
