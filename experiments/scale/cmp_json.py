# Compare two sweep.json (or compare.json) files, ignoring timing keys; print every differing leaf.
import json, sys, re
TIMING = re.compile(r'(per_s|wall|cpu|time|_s$|\.s$|date|started|finished|host|elapsed|duration|revision|ranks|shard|out)', re.I)
def leaves(x, p=''):
    if isinstance(x, dict):
        for k, v in x.items(): yield from leaves(v, f'{p}.{k}' if p else k)
    elif isinstance(x, list):
        for i, v in enumerate(x): yield from leaves(v, f'{p}[{i}]')
    else: yield p, x
a = dict(leaves(json.load(open(sys.argv[1])))); b = dict(leaves(json.load(open(sys.argv[2]))))
keys = sorted(set(a) | set(b)); diff = [k for k in keys if a.get(k, '<missing>') != b.get(k, '<missing>')]
timing = [k for k in diff if TIMING.search(k)]; other = [k for k in diff if not TIMING.search(k)]
print(f'leaves: {len(a)} vs {len(b)}; differing: {len(diff)} ({len(timing)} timing/path-like, {len(other)} other)')
for k in timing[:400]: print('  timing-like:', k, a.get(k, '<missing>'), '|', b.get(k, '<missing>'))
for k in other: print('  OTHER:', k, a.get(k, '<missing>'), '|', b.get(k, '<missing>'))
