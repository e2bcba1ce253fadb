# Item 1, packer only: peak RSS of beadpack.run(..., out=None) (no analysis, nothing written)
# minus the peak RSS of the same python process after `import beadpack`.
# usage: BEADPACK_ROOT=REPO PYTHONPATH=REPO/build/python /usr/bin/python3 m1_py.py METHOD N THREADS
import resource, sys, time, os
def vmrss():
    for l in open('/proc/self/status'):
        if l.startswith('VmRSS'): return int(l.split()[1])
def maxrss(): return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
import beadpack
imp_peak, imp_rss = maxrss(), vmrss()
m, n, t = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
if m == 'dem':
    d = float(os.environ.get('DEM_D', '0.035')); h = round(1.6e-5*n*(0.035/d)**2 + 0.02, 4)
else:
    d = 0.1; h = round(max(1.6e-6*n, 0.01), 4)
s = beadpack.Scene.from_toml(os.environ.get('BEADPACK_ROOT', '.') + '/experiments/scenes/paper-mono-35mm.toml')
s.set('composition.count', n); s.set('container.diameter', d); s.set('container.height', h)
if m == 'dem': s.set('dem.dt_factor', 0.1)
scene_peak = maxrss()
t0 = time.monotonic(); c0 = time.process_time()
p, rec = beadpack.run(s, method=m, seed=1, threads=t, out=None)
wall = time.monotonic() - t0; cpu = time.process_time() - c0
pk = maxrss()
print(m, n, t, d, h, 'import_peak_KiB', imp_peak, 'import_VmRSS_KiB', imp_rss, 'run_peak_KiB', pk,
      'packer_KiB', pk - imp_peak, 'wall_s', round(wall, 3), 'cpu_s', round(cpu, 3),
      'rec_wall_s', rec.get('wall_s'), 'phi', round(rec.get('packing_fraction', float('nan')), 5),
      'load:' + ' '.join(open('/proc/loadavg').read().split()[:3]), flush=True)
