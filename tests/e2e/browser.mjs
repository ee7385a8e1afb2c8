// Launches the system Chromium headless through playwright-core (never a downloaded browser).
import { chromium } from 'playwright-core';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

/**
 * A fresh browser context (its own profile). `options` go to playwright's context, over the
 * defaults: a 1400x900 viewport, say, or `{ viewport, hasTouch: true, isMobile: true }` for a phone.
 */
export async function launch(options = {}) {
  const dir = mkdtempSync(join(tmpdir(), 'jpiaco-chromium-'));
  return chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 900 },
    ...options,
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
    ],
  });
}
