// Waits on the state the page exposes (never on a status text a later message may replace,
// never a fixed sleep): body[data-loads] counts finished loads (a preset, a map file, a run
// report; loaded or refused), body[data-save] is "pending" until the last change's save ran,
// then "saved" or "failed", body[data-saves] counts the saves run.

const count = (page, name) => page.evaluate((n) => Number(document.body.dataset[n] || 0), name);

/** Runs `act` (which starts one load) and resolves once the page has finished that load. */
export async function afterLoad(page, act) {
  const n = await count(page, 'loads');
  await act();
  await page.waitForFunction((k) => Number(document.body.dataset.loads || 0) > k, n);
}

/** Runs `act` (which changes the map) and resolves once its save has run; resolves to "saved" or "failed". */
export async function afterSave(page, act) {
  // No save of an earlier change left to run: the next one run is `act`'s.
  await untilSaved(page, 'of an earlier change', 0);
  const n = await count(page, 'saves');
  await act();
  await untilSaved(page, 'of the change', n + 1);
  return page.evaluate(() => document.body.dataset.save);
}

/** Waits until no save is pending and `saves` have run; a timeout says where the saver stood. */
async function untilSaved(page, what, saves) {
  try {
    await page.waitForFunction((k) => document.body.dataset.save !== 'pending' && Number(document.body.dataset.saves || 0) >= k, saves);
  } catch (e) {
    const at = await page.evaluate(() => ({ ...document.body.dataset })).catch(() => ({}));
    const errors = page.errors ? `; page errors ${JSON.stringify(page.errors)}` : '';
    throw new Error(`the save ${what} did not run: body data ${JSON.stringify(at)}${errors} (${e.message.split('\n')[0]})`);
  }
}

/** The text of the alert of `kind`, or null when none is shown. */
export function alertOf(page, kind) {
  return page.evaluate((k) => {
    const el = document.querySelector(`[data-testid=alert-${k}] .alert-text`);
    return el && !el.closest('[hidden]') ? el.textContent : null;
  }, kind);
}

/** Waits for the run to reach `state` (the controls machine's, `[data-testid=state]`). */
export function untilState(page, state, timeout) {
  return page.waitForSelector(`[data-testid=state][data-state=${state}]`, timeout ? { timeout } : undefined);
}

/**
 * Waits until the run stands where the page asked and shows it (`jpiacoPage.settled()`): with
 * the colonies in workers, a Step, a pause or a change of map is answered a moment later.
 */
export function untilSettled(page, timeout) {
  return page.waitForFunction(() => jpiacoPage.settled(), null, timeout ? { timeout } : undefined);
}
