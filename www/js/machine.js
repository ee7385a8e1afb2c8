// The controls as a small state machine: which control is allowed in which state.
// States: idle (no run yet or after reset), running, paused, finished (K iterations done),
// editing (a stroke or marker drag in progress). A stroke begun while running or paused
// returns to that state (the run goes on on the changed map); one begun otherwise to idle.

const TRANSITIONS = {
  idle: { play: 'running', step: 'paused', reset: 'idle', edit: 'editing' },
  running: { pause: 'paused', finish: 'finished', fail: 'idle', reset: 'idle', edit: 'editing' },
  paused: { play: 'running', step: 'paused', finish: 'finished', fail: 'idle', reset: 'idle', edit: 'editing' },
  finished: { reset: 'idle', edit: 'editing' },
  editing: { done: 'idle', resume: 'running', resumePaused: 'paused' },
};

export class Machine {
  constructor(onChange) {
    this.state = 'idle';
    this.onChange = onChange;
  }

  can(event) {
    return event in TRANSITIONS[this.state];
  }

  /** Applies `event` if the current state allows it; returns whether it did. */
  send(event) {
    const next = TRANSITIONS[this.state][event];
    if (!next) return false;
    const prev = this.state;
    this.state = next;
    this.onChange(next, prev, event);
    return true;
  }
}
