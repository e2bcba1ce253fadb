#!/usr/bin/python3
# Item 2 check: fit deposition RSS on 1e4..4e5 only, predict 1e6, compare with the measured 1e6 run.
import numpy as np
for f, col, lab in (('m1_cli.raw', 5, 'CLI'), ('m1_py.raw', 12, 'packer-only')):
    d = sorted((int(t[1]), float(t[col])) for t in (l.split() for l in open(f)) if t[0] == 'deposition' and t[2] == '2')
    N = np.array([x[0] for x in d if x[0] < 10**6], float); R = np.array([x[1] for x in d if x[0] < 10**6])
    b, a = np.polyfit(N, R, 1); meas = dict(d)[10**6]
    print(f'{lab}: fit 1e4-4e5: a={a/1024:.1f} MiB b={b*1024:.0f} B/bead -> predicted 1e6: {(a+b*1e6)/1024:.1f} MiB, measured {meas/1024:.1f} MiB ({(meas/(a+b*1e6)-1)*100:+.1f} %)')
