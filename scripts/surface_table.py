#!/usr/bin/env python3
"""Markdown tables of `hexmesh --json` surface distances (docs/results/surface.md).

usage: surface_table.py DIR [DIR...]   (files NAME_MODE_TARGET.json, as written by
       for f in samples; hexmesh f --target T --mode M --json > DIR/<f with / as _>_M_T.json)
Per run: V/✗ (valid), Hausdorff / in→out / out→in in % of the input's bbox diagonal, min SJ.
"""
import glob, json, os, sys

runs = {}
for d in sys.argv[1:]:
    for f in glob.glob(os.path.join(d, '*.json')):
        name, mode, target = os.path.basename(f)[:-5].rsplit('_', 2)
        try:
            j = json.load(open(f))
        except (ValueError, OSError):
            j = None
        runs[(name, mode, int(target))] = j

models = sorted({k[0] for k in runs})
cols = sorted({(k[1], k[2]) for k in runs}, key=lambda c: (c[0], c[1]))

def cell(j):
    if j is None:
        return 'timeout'
    s = j['surface_distance']
    return '%s %.3f / %.3f / %.3f, %.2f' % ('✓' if j['valid'] else '✗', 100 * s['hausdorff'],
                                          100 * s['in_to_out'], 100 * s['out_to_in'],
                                          j['quality']['min_scaled_jacobian'])

print('| model | ' + ' | '.join('%s @ %g' % c for c in cols) + ' |')
print('|---|' + '---|' * len(cols))
for m in models:
    print('| %s | ' % m.replace('_', '/', 1) + ' | '.join(
        cell(runs[(m,) + c]) if (m,) + c in runs else '' for c in cols) + ' |')
print()
print('| mode @ target | runs | valid | Hausdorff ≤ 0.3 % | median Hausdorff % | max Hausdorff % | median min SJ |')
print('|---|---|---|---|---|---|---|')
for c in cols:
    js = [runs[(m,) + c] for m in models if (m,) + c in runs and runs[(m,) + c]]
    if not js:
        continue
    h = sorted(100 * j['surface_distance']['hausdorff'] for j in js)
    sj = sorted(j['quality']['min_scaled_jacobian'] for j in js)
    print('| %s @ %g | %d | %d | %d | %.3f | %.3f | %.2f |' % (
        c[0], c[1], len(js), sum(j['valid'] for j in js), sum(x <= 0.3 for x in h),
        h[len(h) // 2], h[-1], sj[len(sj) // 2]))
