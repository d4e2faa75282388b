import assert from 'node:assert/strict';
import { test } from 'node:test';
import { formatValue } from '../../src/stats_view.js';

test('counts get thousands separators, other values four decimals or an exponent', () => {
  assert.equal(formatValue(54560), '54,560');
  assert.equal(formatValue(0.85914), '0.8591');
  assert.equal(formatValue(3.47e-5), '3.47e-5');
  assert.equal(formatValue(12345.6), '1.23e+4');
  // A mean condition number over inverted hexes: a double that is an integer, not a count.
  assert.equal(formatValue(3.684010634257499e34), '3.68e+34');
  assert.equal(formatValue(Infinity), 'Infinity');
  assert.equal(formatValue(undefined), '');
});
