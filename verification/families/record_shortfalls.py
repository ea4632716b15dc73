#!/usr/bin/python3
# Records the default scheme's measured shortfalls in a family file, for its full and fast tiers (and
# its deep tier, when it has one):
#   ep1d family check F.json --tier full --out full.json; ep1d family check F.json --tier fast --out fast.json
#   ep1d family check F.json --tier deep --out deep.json
#   /usr/bin/python3 verification/families/record_shortfalls.py F.json full.json fast.json [deep.json]
# Each miss becomes {tier, member, criterion, region, bound, measured, reason} (region, the exact solution's
# constant state by index, for plateau, falling and yield misses; one entry per region): the bound is 1.5x the measured
# plateau error or yield deficit (room for round-off-level kernel changes that move a shock by a
# fraction of a cell; the hard scenes use the same margin), or the measured order less 0.05. Review
# the reasons before committing: they are the explanation the suite prints.
import json,sys
fam_path, full_json, fast_json = sys.argv[1:4]
deep_json = sys.argv[4] if len(sys.argv) > 4 else None
fam=json.load(open(fam_path))
if ('deep' in fam['tiers']) != (deep_json is not None):
    raise SystemExit("the family has a deep tier: pass its check's JSON too" if deep_json is None else "the family has no deep tier")
REASON_SHOCK=("behind a strong plastic or overdriven shock, whose faces the default flattens to first order (solver/MODEL.md "
  "4.1): a yield deficit fixed in the cells, the imprint of a density error of ~1e-6 magnified by (4/3) mu / (2 Y0 / 3) "
  "(915 for beryllium). Two kinds are measured. The shock's start-up: tantalum -> beryllium 1000, region 2, is largest ~90 "
  "cells from the contact at every N, 8.4e-4 at N = 3200 and 4.5e-4 at 6400, once the window's margin has moved past those "
  "cells. The post-shock density's slow approach to its exact value: behind beryllium -> molybdenum 1000's shock (region 2) "
  "it is under it for the first ~500 cells the shock crosses, which keeps the cells behind on the yield surface, then 1.2e-6 "
  "over it, and the cells shocked after that unload by ~1e-3; the band of such cells grows with N (2.1e-5, 9.4e-4, 1.2e-3 "
  "at N = 1600, 3200, 6400). The scheme is self-similar in cells (Solvers.ARiemannProblemIsSelfSimilarInCells), so an "
  "imprint made a fixed number of cells from a wave has the same amplitude at every N, and a jump of rho and s_xx at "
  "constant u and sigma is a contact-family mode of zero speed in mass coordinates, which nothing moves or diffuses "
  "(solver/MODEL.md 1.8). u, sigma and rho in the same windows are at most 1.6e-5; without the flattening the deficits "
  "are up to 0.13 and the overdriven members' s_xx orders 0.37")
REASON_RESOLVED=("a state next to lead's elastic release wave (a jump of all of s_xx, 2 Y0 / 3, and of ~1 % of sigma): to "
  "N = 3200 the captured elastic front and the plastic fan's head are a few cells apart (lead-beryllium separation's region 1 "
  "spans 4, 11, 23 and 45 cells at N = 800 to 6400) and the measured cells are the edge of their smear; it converges once "
  "resolved (lead-beryllium separation regions 0 and 1: 1.4e-8 and 1.2e-5 at N = 6400, where the deep tier holds them; "
  "lead-tungsten pre-stressed region 1: 8.9e-7 at N = 6400)")
REASON_STARTUP=("the state between lead's plastic release fan and its contact with beryllium, on the tension yield surface: "
  "the start-up transient of the initial discontinuity at this impedance-mismatched contact (a pressure excursion of ~1e-5 of "
  "p; a start-up error narrows with N but keeps its amplitude) rides with the captured fan's tail, and each cell the tail "
  "leaves is recompressed by it and unloads elastically by ~0.25 of it (1.9e3 Pa of 5.3e6 at N = 6400; lead's 2 Y0 / 3 is "
  "under 1e-2 of its pressure, so this is 2e-6 of sigma). u, sigma and rho converge (1e-6); the deficit grows with N as the "
  "scheme's dissipation falls (the default: 3.5e-4 at N = 6400), and is much the same with z-squared's weights alone, "
  "average-rate, cell-widths and CFL 0.2 (3.0e-4 to 3.1e-4 at N = 6400), first-order Godunov (4e-4 at N = 3200 and 6400) and the exact Riemann solver (9.9e-4 at 3200); the "
  "other weights leave larger errors of their own there (z 6.3e-4, liu-relative 2.8e-3, z4 6.4e-3, js 6.4e-2, liu 0.14 at N = "
  "6400). It is absent from a lead-lead separation and from a run started from the exact solution "
  "at t = 0.1 us: a start-up error, kept by the plastic model's path dependence where a fluid would let it pass")
REASON_FREE=("the state behind a free surface's plastic release fan, on the tension yield surface: each cell keeps the "
  "yield deficit that its passage through the captured fan left (the plastic model's path dependence: a compressive wiggle "
  "of the third-order path unloads it elastically). Cells released early, while the fan centred on the surface spanned a "
  "few cells, keep the most (~9.6e-4 of the yield value 10 to 50 cells from the surface, at every N); at a fixed x the "
  "deficit falls at first order (1 mm from the surface: 5.3e-4, 2.7e-4 and 1.4e-4 at N = 1600, 3200 and 6400), and so does "
  "the measuring window's, which starts a fixed fraction of the region from the surface (8.2e-4, 2.6e-4 and 1.3e-4 at N = "
  "800, 3200 and 6400). First-order Godunov, whose path is monotone, leaves at most 3.4e-5 at N = 3200")
REASON_ORDER=("fitted L1 order of a problem of elastic jumps and a contact (elastic-only, or just above the elastic "
  "limit where the plastic shock is weak): 0.80 to two digits, the asymptote of captured linearly degenerate-like jumps")
REASON_FLAT=("a plateau behind a plastic shock strong enough for the default's flattening (strain jump above 0.01, "
  "solver/MODEL.md 4.1) whose yield deficit stays at one value, below the plateau criterion, from N = 1600 on: "
  "tungsten -> copper 300, region 3 (the copper): 1.1e-4, 6.7e-5 and 9.6e-5 at N = 1600, 3200 and 6400; aluminium -> "
  "tungsten 300, region 2 (the aluminium): 2.5e-5, 2.5e-5 and 2.8e-5. An imprint fixed in cells, like those behind "
  "the 1000 m/s shocks (their shortfalls): the scheme is self-similar in cells, so it keeps its amplitude at every N "
  "(solver/MODEL.md 1.8). u, sigma and rho in the same windows fall, to at most 1.8e-6 at N = 6400; as a strain the "
  "deficit is 1.4e-6 and 1.5e-7")
REASON_FALL=("pre-asymptotic: the error rises at the finest refinement by less than a factor two while within a decade of "
  "the criterion (the region spans few cells at the coarse levels)")
def reason(member, crit, where, tier):
    if crit.startswith('order'):
        return REASON_ORDER if 'elastic' in member.split('/')[-1] or 'above-hel' in member else REASON_SHOCK
    if 'elastic-rarefaction' in where: return REASON_RESOLVED
    if 'plastic-rarefaction / contact' in where or 'contact / plastic-rarefaction' in where: return REASON_STARTUP
    if 'boundary /' in where or '/ boundary' in where: return REASON_FREE
    if 'rarefaction' in where: raise SystemExit("no recorded diagnosis for "+member+", "+where+": write one")
    if crit=='falling': return REASON_FALL if tier=='fast' else REASON_FLAT
    return REASON_SHOCK
out=[]
for tier,path in (('full',full_json),('fast',fast_json))+((('deep',deep_json),) if deep_json else ()):
    d=json.load(open(path))
    for m in d['members']:
        if 'study' not in m:
            raise SystemExit("member failed to run: "+m['member'])
        for mi in sorted(m['misses'], key=lambda mi: (mi['criterion'], mi.get('region', -1))):
            c=mi['criterion']; v=mi['value']; where=mi['where']
            if c.startswith('order'): bound=round(v-0.05,2)
            elif c=='falling': bound=0.0
            else: bound=float('%.2g'%(1.5*v))
            e={"tier":tier,"member":m['member'],"criterion":c}
            if 'region' in mi: e["region"]=mi['region']
            e.update({"bound":bound,"measured":float('%.3g'%v),"reason":reason(m['member'],c,where,tier)})
            out.append(e)
fam['shortfalls']=out
open(fam_path,'w').write(json.dumps(fam,indent=1,ensure_ascii=False)+"\n")
print(len(out),"shortfalls")
