// A worker that dies (a crash of the module, running out of memory) while the page waits on
// it: the page says so, replaces the worker, and cuts again. The death is real: the worker's
// test hook makes its next request throw outside any request's handling, which ends in the
// worker's error event, as a trap or an out-of-memory abort does.
import assert from 'node:assert/strict';
import { before, test } from 'node:test';
import { session } from './harness.js';

const browser = session();
let page;
before(async () => {
  page = await browser.ready;
});

async function runAndWait() {
  const before = await page.evaluate(() => window.hexcutApp.state.result);
  await page.getByTestId('run').click();
  await page.waitForFunction((old) => window.hexcutApp.state.result !== old && !window.hexcutApp.worker.busy, before);
}

test('a worker that dies during a cut leaves a message, and the page cuts again', async () => {
  await page.locator('#cells').fill('12');
  await runAndWait();
  const hexes = await page.evaluate(() => window.hexcutApp.state.result.mesh.stats.hexes);
  assert.ok(hexes > 0);

  assert.equal(await page.evaluate(() => window.hexcutApp.worker.request('dieOnNextRequest')), null);
  await page.getByTestId('run').click();
  const error = page.getByTestId('error');
  await error.waitFor();
  assert.match(await error.textContent(),
    /The cut failed: The hexcut worker stopped \(.*the worker was told to die \(test hook\).*\); it has been restarted\./);
  assert.match(await page.locator('#stage').textContent(), /failed/);
  await page.waitForFunction(() => !window.hexcutApp.worker.busy && !document.querySelector('[data-testid="run"]').disabled);

  // A fresh worker: the same cut gives the same mesh, and the message is gone.
  await runAndWait();
  assert.equal(await error.isHidden(), true);
  assert.equal(await page.evaluate(() => window.hexcutApp.state.result.mesh.stats.hexes), hexes);
});

test('no console errors on the page', () => {
  assert.deepEqual(browser.errors, []);
});
