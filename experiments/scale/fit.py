#!/usr/bin/python3
# Fits for items 1 and 2 from m1_cli.raw and m1_py.raw.  /usr/bin/python3 fit.py > fit.raw
import numpy as np
GiB = 2**30; BUDGET_KiB = 0.9*24*GiB/1024
def rows(f):
    out = []
    for l in open(f):
        t = l.split()
        out.append(t)
    return out
cli = rows('m1_cli.raw'); py = rows('m1_py.raw')
def lin(N, R):  # R in KiB
    N = np.array(N, float); R = np.array(R, float)
    b, a = np.polyfit(N, R, 1)
    res = R - (a + b*N)
    return a, b, res
def pw(N, T):
    p, c = np.polyfit(np.log(N), np.log(T), 1); return p, np.exp(c)
print('== peak RSS = a + b N (least squares); a in MiB, b in bytes/bead; local slopes between successive sizes')
sets = {
 'deposition CLI (t2)': [(int(r[1]), float(r[5])) for r in cli if r[0]=='deposition' and r[2]=='2'],
 'ls CLI (t2)':         [(int(r[1]), float(r[5])) for r in cli if r[0]=='ls' and r[2]=='2'],
 'ls CLI (t1)':         [(int(r[1]), float(r[5])) for r in cli if r[0]=='ls' and r[2]=='1'],
 'dem CLI (t1)':        [(int(r[1]), float(r[5])) for r in cli if r[0]=='dem' and r[2]=='1'],
 'deposition packer-only (py, t2)': [(int(r[1]), float(r[12])) for r in py if r[0]=='deposition'],
 'ls packer-only (py, t2)':         [(int(r[1]), float(r[12])) for r in py if r[0]=='ls'],
 'dem packer-only (py, t1)':        [(int(r[1]), float(r[12])) for r in py if r[0]=='dem'],
}
fits = {}
for k, v in sets.items():
    v = sorted(v); N = [x[0] for x in v]; R = [x[1] for x in v]
    a, b, res = lin(N, R); fits[k] = (a, b)
    loc = [round((R[i+1]-R[i])/(N[i+1]-N[i])*1024) for i in range(len(N)-1)]
    nmax = (BUDGET_KiB - a)/b
    print(f'{k:34s} N={N} RSS_KiB={R}\n   a={a/1024:.1f} MiB  b={b*1024:.0f} B/bead  residuals_KiB={np.round(res).astype(int).tolist()}  local slopes B/bead={loc}  N_max(21.6 GiB)={nmax:.3g}')
print()
print('== time: packer wall and cpu (run.json) fit T = c N^p, and T per bead')
tsets = {
 'deposition t2': [(int(r[1]), float(r[9]), float(r[10]), float(r[6])) for r in cli if r[0]=='deposition' and r[2]=='2'],
 'ls t2':         [(int(r[1]), float(r[9]), float(r[10]), float(r[6])) for r in cli if r[0]=='ls' and r[2]=='2'],
 'ls t1':         [(int(r[1]), float(r[9]), float(r[10]), float(r[6])) for r in cli if r[0]=='ls' and r[2]=='1'],
 'dem t1':        [(int(r[1]), float(r[9]), float(r[10]), float(r[6])) for r in cli if r[0]=='dem' and r[2]=='1'],
}
for k, v in tsets.items():
    v = sorted(v); N = np.array([x[0] for x in v], float); W = np.array([x[1] for x in v]); C = np.array([x[2] for x in v]); TOT = np.array([x[3] for x in v])
    pw_, cw = pw(N, W); pc, cc = pw(N, C); pt, ct = pw(N, TOT)
    print(f'{k:14s} N={N.astype(int).tolist()} pack_wall_s={np.round(W,2).tolist()} pack_cpu_s={np.round(C,2).tolist()} cli_total_wall_s={TOT.tolist()}')
    print(f'   p(wall)={pw_:.2f} p(cpu)={pc:.2f} p(total wall incl. analysis)={pt:.2f}; wall us/bead={np.round(W/N*1e6,2).tolist()} cpu us/bead={np.round(C/N*1e6,2).tolist()}')
    m = k.split()[0]
    key = {'deposition':'deposition packer-only (py, t2)','ls':'ls packer-only (py, t2)','dem':'dem packer-only (py, t1)'}[m]
    a, b = fits[key]; nmax = (BUDGET_KiB - a)/b
    a2, b2 = fits[{'deposition':'deposition CLI (t2)','ls':'ls CLI (t2)','dem':'dem CLI (t1)'}[m]]; nmax2 = (BUDGET_KiB - a2)/b2
    for nm, lab in ((nmax, 'packer-only N_max'), (nmax2, 'CLI N_max')):
        tw = W[-1]*(nm/N[-1])**pw_; tl = W[-1]*(nm/N[-1])   # from the largest size: fitted p and linear
        tt = TOT[-1]*(nm/N[-1])**pt
        print(f'   {lab}={nm:.3g}: pack wall ~ {tw/3600:.3g} h (fitted p), {tl/3600:.3g} h (linear from largest); CLI total ~ {tt/3600:.3g} h (fitted p)')
