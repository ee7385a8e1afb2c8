// The parameters panel: one field per parameter of Rust's table (`Planner.paramSchema()`;
// the switches have their own checkboxes), in one collapsible group per schema `group`
// (colony, jpiaco, limits). A value the planner refuses shows its message next to the
// field and is not applied. It builds and reads the fields; the page binds their changes
// (`bind`).

/** To 1e-9, as the CLI rounds a length in metres to cells (0.3 / 0.05 is 6, not 5.999…). */
const round9 = (v) => Math.round(v * 1e9) / 1e9;
const LENGTH = { cells: '(cells)', metres: '(m)', toCells: (v, r) => round9(v / r), fromCells: (v, r) => round9(v * r) };
/**
 * The parameters in cell units that a map placed in the world (a ROS map, with its
 * resolution `r`) also shows, and takes, in metres, as the CLI reads them on a ROS map: a
 * second field beside the first, with its unit in place of the cells' in the label.
 */
const IN_METRES = {
  robotRadius: LENGTH,
  inflationRadius: LENGTH,
  costScaling: { cells: '(per cell)', metres: '(per m)', toCells: (v, r) => v * r, fromCells: (v, r) => round9(v / r) },
};

/** The groups in panel order, with their headings; a group not listed here comes last. */
const GROUPS = [
  ['colony', 'Colony (both boards)'],
  ['jpiaco', 'JPIACO settings'],
  ['limits', 'Limits and seed'],
];

export class ParamsPanel {
  constructor(form, world) {
    this.form = form;
    this.world = world;
    this.inputs = {};
    this.errors = {};
    this.specs = {};
    this.metres = {};
    this.build();
  }

  /**
   * A `<details>` per group that has fields, open at first (the user folds what they do not
   * need), in GROUPS order; returns the fields' container per group name.
   */
  buildGroups() {
    const { schema, switches } = this.world;
    const groups = {};
    const names = new Set([...GROUPS.map(([g]) => g), ...schema.map((s) => s.group)]);
    for (const g of names) {
      if (!schema.some((s) => s.group === g && !switches.includes(s.name))) continue;
      const details = document.createElement('details');
      details.className = 'param-group';
      details.id = `params-${g}`;
      details.dataset.group = g;
      details.open = true;
      const summary = document.createElement('summary');
      summary.textContent = (GROUPS.find(([n]) => n === g) || [g, g])[1];
      const fields = document.createElement('div');
      fields.className = 'fields';
      details.append(summary, fields);
      this.form.append(details);
      groups[g] = fields;
    }
    return groups;
  }

  /** One field per parameter of the schema, in its order, in its group's section. */
  build() {
    const groups = this.buildGroups();
    for (const spec of this.world.schema) {
      const { name } = spec;
      if (this.world.switches.includes(name)) continue;
      const label = document.createElement('label');
      label.htmlFor = `param-${name}`;
      label.textContent = spec.label;
      let input;
      if (spec.kind === 'choice') {
        input = document.createElement('select');
        for (const v of spec.choices) {
          const o = document.createElement('option');
          o.value = v;
          o.textContent = v;
          input.append(o);
        }
      } else {
        input = document.createElement('input');
        input.type = 'number';
        input.step = spec.kind === 'int' ? '1' : 'any';
        input.min = String(spec.min);
        input.max = String(spec.max);
        if (spec.auto) input.placeholder = 'auto';
      }
      input.id = `param-${name}`;
      input.dataset.param = name;
      input.dataset.group = spec.group;
      input.title = `${spec.meaning}; ${spec.allowed}`;
      const error = document.createElement('div');
      error.className = 'field-error';
      error.id = `param-${name}-error`;
      error.setAttribute('aria-live', 'polite');
      groups[spec.group].append(label, input);
      if (IN_METRES[name]) groups[spec.group].append(...this.buildMetres(spec));
      groups[spec.group].append(error);
      this.inputs[name] = input;
      this.errors[name] = error;
      this.specs[name] = spec;
    }
    this.refresh();
  }

  /** The metres field of `spec` (its label and input), hidden until a map has a placement. */
  buildMetres(spec) {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.id = label.htmlFor = `param-${spec.name}-m`;
    label.textContent = spec.label.replace(IN_METRES[spec.name].cells, IN_METRES[spec.name].metres);
    input.type = 'number';
    input.step = 'any';
    input.min = '0';
    input.dataset.metresOf = spec.name;
    input.title = `${spec.meaning}; here in metres, by this map's resolution`;
    label.hidden = input.hidden = true;
    this.metres[spec.name] = { label, input };
    return [label, input];
  }

  /** Calls `onApplied(name)` after each field's change the planner took. */
  bind(onApplied) {
    for (const [name, input] of Object.entries(this.inputs)) {
      input.addEventListener('change', () => { if (this.apply(name)) onApplied(name); });
    }
    for (const [name, { input }] of Object.entries(this.metres)) {
      input.addEventListener('change', () => { if (this.applyMetres(name)) onApplied(name); });
    }
  }

  /** The metres fields: shown, with the current value, while the map has a placement. */
  showMetres() {
    const placed = this.world.placement();
    const params = this.world.params();
    for (const [name, { label, input }] of Object.entries(this.metres)) {
      label.hidden = input.hidden = !placed;
      input.value = placed ? String(IN_METRES[name].fromCells(params[name], placed.resolution)) : '';
      input.classList.remove('invalid');
    }
  }

  /** Sets parameter `name` from its metres field (converted by the map's resolution). */
  applyMetres(name) {
    const { input } = this.metres[name];
    const placed = this.world.placement();
    const metres = input.value.trim() === '' ? NaN : Number(input.value);
    try {
      if (!placed) throw new Error('this map has no resolution (open a ROS map)');
      if (!Number.isFinite(metres)) throw new Error('it must be a number');
      this.world.setParams({ [name]: IN_METRES[name].toCells(metres, placed.resolution) });
      this.inputs[name].value = String(this.world.params()[name]);
      this.inputs[name].classList.remove('invalid');
      this.errors[name].textContent = '';
      input.classList.remove('invalid');
      return true;
    } catch (e) {
      input.classList.add('invalid');
      this.errors[name].textContent = `${input.value} ${IN_METRES[name].metres}: ${e.message} (not applied)`;
      return false;
    }
  }

  /** Shows the planner's current values. */
  refresh() {
    const params = this.world.params();
    for (const [name, input] of Object.entries(this.inputs)) {
      const v = params[name];
      input.value = v == null ? '' : String(v);
      input.classList.remove('invalid');
      this.errors[name].textContent = '';
    }
    this.showMetres();
  }

  /** Sets the field's value in the planner; returns whether it was taken. */
  apply(name) {
    const input = this.inputs[name];
    let value;
    const spec = this.specs[name];
    if (spec.kind === 'choice') value = input.value;
    else if (input.value.trim() === '' && spec.auto) value = null;
    else value = input.value.trim() === '' ? NaN : Number(input.value);
    try {
      this.world.setParams({ [name]: value });
      input.classList.remove('invalid');
      this.errors[name].textContent = '';
      return true;
    } catch (e) {
      input.classList.add('invalid');
      this.errors[name].textContent = `${e.message} (not applied)`;
      return false;
    }
  }
}
