// Messages the user must act on (storage full, a refused file, an unreachable goal, …): one
// entry per kind in the page's alert list, which stays until the page clears it (its cause
// went away) or the user dismisses it. Routine text goes to the status line and never
// replaces an alert; a kind raised again replaces its own entry only.

export class Alerts {
  /** `list`: the `<ul data-testid="alerts">`, hidden while it is empty. */
  constructor(list) {
    this.list = list;
    /** kind -> its `<li>`, in the order first raised. */
    this.items = new Map();
  }

  /** Shows `text` as the alert of `kind` (`alert-<kind>`, dismissed by `dismiss-<kind>`). */
  raise(kind, text) {
    let item = this.items.get(kind);
    if (!item) {
      item = document.createElement('li');
      item.dataset.testid = `alert-${kind}`;
      item.dataset.kind = kind;
      const message = document.createElement('span');
      message.className = 'alert-text';
      const dismiss = document.createElement('button');
      dismiss.type = 'button';
      dismiss.className = 'small';
      dismiss.dataset.testid = `dismiss-${kind}`;
      dismiss.textContent = 'Dismiss';
      dismiss.addEventListener('click', () => this.clear(kind));
      item.append(message, ' ', dismiss);
      this.items.set(kind, item);
      this.list.append(item);
    }
    // User text (file names) is only ever set as text.
    item.querySelector('.alert-text').textContent = text;
    item.querySelector('button').setAttribute('aria-label', `Dismiss: ${text}`);
    this.sync();
  }

  /** Removes the alert of `kind`, if it is shown. */
  clear(kind) {
    const item = this.items.get(kind);
    if (!item) return;
    item.remove();
    this.items.delete(kind);
    this.sync();
  }

  sync() {
    this.list.hidden = this.items.size === 0;
    this.list.dataset.count = String(this.items.size);
  }
}
