// Chapter 8 calculators (dimensional analysis and similarity): deep links with `vars`, the row
// editor (rows added and removed, the URL follows), π groups read back from data-value,
// invalid units and formulas, presets, similarity numbers and scale factors.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

const FALLING = 'vars=y:m,y0:m,v0:m/s,g:m/s%5E2,t:s';

/** The groups of [data-out=groups] as a list of { name: exponent } maps. */
function parseGroups(text) {
  return text.split(';').map((g) =>
    Object.fromEntries(
      g.trim().split('*').map((f) => {
        const [name, power] = f.split('^');
        return [name, power === undefined ? 1 : Number(power)];
      }),
    ),
  );
}

const rows = () => h.page.locator('[data-rows="vars"] [data-row]');

describe('buckingham', () => {
  test('deep link with vars: N, D, rank, groups read back', async () => {
    await h.openCalc('buckingham', `${FALLING}&repeat=y0,t`);
    assert.equal(await h.waitSi('N'), 5);
    assert.equal(await h.readSi('D'), 2);
    assert.equal(await h.readSi('rank'), 2);
    assert.equal(await h.readSi('n_groups'), 3);
    const groups = parseGroups(await waitUntil(() => h.readValue('groups')));
    // The book's y/y0, v0·t/y0, g·t²/y0 (8.3).
    assert.deepEqual(groups, [{ y: 1, y0: -1 }, { y0: -1, v0: 1, t: 1 }, { y0: -1, g: 1, t: 2 }]);
    assert.equal(await rows().count(), 5, 'one row per variable');
    const matrix = await h.readValue('matrix');
    assert.equal(matrix, ',y,y0,v0,g,t;m,1,1,1,1,0;s,0,0,-1,-2,1');
    assert.ok((await h.page.locator('.out-table td').count()) === 10, 'the matrix is drawn as a table');
    assert.ok((await h.page.locator('[data-note="buckingham.note.not_unique"]').count()) === 1);
    assert.deepEqual(await h.findNaN(), []);
  });

  test('rows added and removed: the URL and the groups follow', async () => {
    await h.openCalc('buckingham', 'vars=w:m/s,v:m/s,p:N/m%5E2');
    assert.equal(await h.waitSi('n_groups'), 1);
    assert.equal(await h.readSi('D'), 3);
    assert.equal(await h.readSi('rank'), 2, 'D = 3 but rank 2 (errata B11)');
    await h.page.locator('[data-add-row="vars"]').click();
    await h.settle();
    assert.equal(await rows().count(), 4);
    const last = rows().nth(3);
    await last.locator('[data-cell="0"]').fill('H');
    await last.locator('[data-cell="1"]').fill('Pa');
    await h.settle();
    await waitUntil(() => h.readSi('n_groups'), (v) => v === 2, { message: 'two groups with H' });
    assert.equal(h.query().get('vars'), 'w:m/s,v:m/s,p:N/m^2,H:Pa');
    const groups = parseGroups(await h.readValue('groups'));
    assert.equal(groups.length, 2);
    assert.ok(groups.some((g) => g.p && g.H), `a group of p and H: ${JSON.stringify(groups)}`);
    await rows().nth(1).locator('[data-remove-row]').click();
    await h.settle();
    assert.equal(await rows().count(), 3);
    assert.equal(h.query().get('vars'), 'w:m/s,p:N/m^2,H:Pa');
    await waitUntil(() => h.readSi('n_groups'), (v) => v === 1, { message: 'one group after removing v' });
    await h.reload();
    assert.equal(await rows().count(), 3, 'the rows come back from the URL');
    assert.equal(await h.readSi('n_groups'), 1);
  });

  test('unknown unit: a message naming it, no groups', async () => {
    await h.openCalc('buckingham', FALLING);
    await h.waitSi('n_groups');
    await rows().nth(2).locator('[data-cell="1"]').fill('furlong');
    await h.settle();
    const message = await waitUntil(() => h.errorText('vars'), (t) => t !== null);
    assert.match(message, /furlong/);
    assert.equal(await h.readValue('groups'), null);
    assert.equal(await h.siAttr('n_groups'), null);
    assert.deepEqual(await h.findNaN(), []);
  });

  test('dependent repeating variables: a clear message', async () => {
    await h.openCalc('buckingham', `${FALLING}&repeat=y,y0`);
    const message = await waitUntil(() => h.errorText('repeat'), (t) => t !== null);
    assert.match(message, /dependent/);
    await h.setInput('repeat', 'g,t');
    await waitUntil(() => h.readValue('groups'), (v) => v !== null);
    assert.equal(await h.errorText('repeat'), null);
  });

  test('presets: brake-pad wear with hardness', async () => {
    await h.openCalc('buckingham');
    await h.page.locator('[data-preset="brake-wear-hardness"]').click();
    await h.settle();
    await waitUntil(() => h.readValue('groups'), (v) => v === 'w*v^-1; p*H^-1');
    assert.equal(h.query().get('repeat'), 'v,H');
  });
});

describe('homogeneity', () => {
  test('8.1: S = 3', async () => {
    await h.openCalc('homogeneity');
    assert.equal(await h.waitSi('exponent'), 3);
    assert.equal(await h.readValue('homogeneous'), 'true');
    assert.equal(await h.readValue('rhs'), 'm^(S-2)');
  });

  test('a wrong formula, then a broken one', async () => {
    await h.openCalc('homogeneity', 'formula=y%20%3D%20y0%20%2B%20v0*t%5E2&vars=y:m,y0:m,v0:m/s,t:s');
    await waitUntil(() => h.readValue('homogeneous'), (v) => v === 'false');
    await h.setInput('formula', 'y = y0 + v0*t');
    await waitUntil(() => h.readValue('homogeneous'), (v) => v === 'true');
    await h.setInput('formula', 'y = y0 +');
    const message = await waitUntil(() => h.errorText('formula'), (t) => t !== null);
    assert.ok(message.length > 10, message);
    assert.deepEqual(await h.findNaN(), []);
  });
});

describe('similarity and scaling', () => {
  test('Reynolds number of water in a pipe', async () => {
    await h.openCalc('similarity', 'number=Re&u=0.02&d=0.05&nu=0.000001');
    assertClose(await h.waitSi('value'), 1000, 1e-9, 'Re');
    assert.equal(await h.readValue('regime'), 'laminar');
    await h.setInput('u', '1');
    await waitUntil(() => h.readValue('regime'), (v) => v === 'turbulent');
  });

  test('Froude number: only its quantities are shown', async () => {
    await h.openCalc('similarity', 'number=Fr&u=1&d=1');
    assertClose(await h.waitSi('value'), 1 / 9.81, 1e-9, 'Fr');
    assert.equal(await h.page.locator('[data-in="nu"]').count(), 0);
  });

  test('scaling by strain rate (8.10)', async () => {
    await h.openCalc('scaling', 'L_p=20&L_m=1&law=strain-rate&v_p=10');
    assertClose(await h.waitSi('v_m'), 0.5, 1e-12, 'v_m');
    assertClose(await h.readSi('k_t'), 1, 1e-12, 'k_t');
    await h.setInput('law', 'froude');
    await waitUntil(() => h.readSi('k_a'), (v) => Math.abs(v - 1) < 1e-12);
    await h.setInput('L_m', '-1');
    await waitUntil(() => h.errorText('L_m'), (t) => t !== null);
    assert.equal(await h.siAttr('v_m'), null);
  });

  for (const id of ['buckingham', 'homogeneity', 'similarity', 'scaling']) {
    test(`${id}: opens from the index`, async () => {
      await h.open('');
      await h.page.locator(`a[href*="c=${id}"]`).first().click();
      await h.settle();
      assert.equal(await h.page.locator(`section[data-calculator="${id}"]`).count(), 1);
      assert.deepEqual(await h.findNaN(), []);
    });
  }
});
