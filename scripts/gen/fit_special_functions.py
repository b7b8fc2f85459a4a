import mpmath as mp, sys
mp.mp.dps = 50
sp = mp.sqrt(mp.pi)
def erfcx(w): return mp.erfc(w)*mp.e**(w*w)
def K(w): return 1/(sp*erfcx(w)) - w
def D(v): return sp/2*mp.e**(-v*v)*mp.erfi(v)
def estrin(c, t):
    p = [c[2*i] + t*c[2*i+1] if 2*i+1 < len(c) else c[2*i] for i in range((len(c)+1)//2)]
    x = t*t
    while len(p) > 1:
        p = [p[2*i] + x*p[2*i+1] if 2*i+1 < len(p) else p[2*i] for i in range((len(p)+1)//2)]
        x = x*x
    return p[0]
def fit_t(g, deg):
    poly, err = mp.chebyfit(g, [-1, 1], deg + 1, error=True)
    return [float(c) for c in reversed(poly)]  # ascending
fits = {}
C = mp.mpf(3)
def gK(t):
    if t >= 1: return mp.mpf(0)
    return K(C*(1+t)/(1-t))
fits['kErfcxK'] = (fit_t(gK, int(sys.argv[1]) if len(sys.argv) > 1 else 30), 'K(x) = 1/(√π·erfcx(x)) − x in t = (x − 3)/(x + 3)')
fits['kDawsonSmall'] = (fit_t(lambda t: (lambda s: D(mp.sqrt(s))/mp.sqrt(s) if s > 0 else mp.mpf(1))((t + 1)/2), 12), 'D(v)/v in t = 2v² − 1, v ≤ 1')
for name, a, b, deg in (('kDawson1', 1, 2.5, int(sys.argv[2])), ('kDawson2', 2.5, 4, int(sys.argv[3])), ('kDawson3', 4, 6, int(sys.argv[3]))):
    a = mp.mpf(a); b = mp.mpf(b)
    fits[name] = (fit_t(lambda t: D((a + b)/2 + (b - a)/2*t), deg), f'D(v) in t = (v − {float((a+b)/2)})/{float((b-a)/2)}, {float(a)} < v ≤ {float(b)}')
def Hr(r):
    if r == 0: return mp.mpf(1)
    v = 1/mp.sqrt(2*r); return (2*v*D(v) - 1)/r
fits['kDawsonLarge'] = (fit_t(lambda t: Hr((t + 1)/144), int(sys.argv[4])), 'h(v)/r in t = 144r − 1, r = 1/(2v²), v > 6')
# double-precision check
import random
random.seed(3)
def check(name, f_true, xs, tmap, post):
    c = fits[name][0]; worst = 0
    for x in xs:
        t = tmap(x); val = post(x, estrin(c, t)); ref = f_true(mp.mpf(x))
        worst = max(worst, float(abs(val - ref)/abs(ref)))
    print(name, "deg", len(c) - 1, "double rel err", worst, "max|c|", max(abs(v) for v in c))
check('kErfcxK', erfcx, [10**random.uniform(-8, 3) for _ in range(500)] + [0.0, 2.9, 3.0, 50.0], lambda x: (x - 3)/(x + 3), lambda x, k: 1/(float(sp)*(x + k)))
check('kDawsonSmall', D, [random.uniform(1e-8, 1) for _ in range(300)], lambda v: 2*v*v - 1, lambda v, p: v*p)
check('kDawson1', D, [random.uniform(1, 2.5) for _ in range(300)], lambda v: (v - 1.75)/0.75, lambda v, p: p)
check('kDawson2', D, [random.uniform(2.5, 4) for _ in range(300)], lambda v: (v - 3.25)/0.75, lambda v, p: p)
check('kDawson3', D, [random.uniform(4, 6) for _ in range(300)], lambda v: (v - 5), lambda v, p: p)
check('kDawsonLarge', lambda v: 2*v*D(v) - 1, [random.uniform(6, 100) for _ in range(200)] + [10**random.uniform(2, 8) for _ in range(50)], lambda v: 144/(2*v*v) - 1, lambda v, p: p/(2*v*v))
import json
json.dump({k: v for k, v in fits.items()}, open('/tmp/gen/fits.json', 'w'))
