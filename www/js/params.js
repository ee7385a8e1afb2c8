// The parameters panel: one field per parameter of Rust's table (`Planner.paramSchema()`;
// the switches have their own checkboxes), in one collapsible group per schema `group`
// (colony, jpiaco, limits). A value the planner refuses shows its message next to the
// field and is not applied. It builds and reads the fields; the page binds their changes
// (`bind`).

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
      groups[spec.group].append(label, input, error);
      this.inputs[name] = input;
      this.errors[name] = error;
      this.specs[name] = spec;
    }
    this.refresh();
  }

  /** Calls `onApplied(name)` after each field's change the planner took. */
  bind(onApplied) {
    for (const [name, input] of Object.entries(this.inputs)) {
      input.addEventListener('change', () => { if (this.apply(name)) onApplied(name); });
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
