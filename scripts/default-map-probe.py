#!/usr/bin/env python3
"""POV-Ray 3.7's default colour maps: for each pattern named, povray's `function { pigment { P } }`
beside `function { pattern { P } }` at 1500 pseudo-random points, sorted by the pattern's value
and cut into pieces where the colour stops being linear in it. Prints each piece's ends; a
piece of one colour is a step. The maps in src/shading/pattern.cpp (default_color_map) come
from it; tests/sdl_probes/default_colours.pov checks them.

  scripts/default-map-probe.py agate bozo marble wood radial "mandel 1000"
"""
import subprocess,re,sys
pats=sys.argv[1:]
N=1500
lines=['#declare S = seed(7);\n']
for i,p in enumerate(pats):
    lines.append('#declare F%d = function { pigment { %s } }\n#declare V%d = function { pattern { %s } }\n'%(i,p,i,p))
for i,p in enumerate(pats):
    lines.append('#declare K=0; #while (K<%d) #declare Q=<rand(S)*6-3,rand(S)*6-3,rand(S)*6-3>; #declare C=F%d(Q.x,Q.y,Q.z); #debug concat("P%d ", str(V%d(Q.x,Q.y,Q.z),0,7), " ", str(C.red,0,7), " ", str(C.green,0,7), " ", str(C.blue,0,7), "\\n") #declare K=K+1; #end\n'%(N,i,i,i))
import tempfile, os
tmp = tempfile.mkdtemp()
scene = os.path.join(tmp, 'probe.pov')
open(scene,'w').write(''.join(lines))
r=subprocess.run(['povray','+I' + scene,'+W8','+H8','-D','-F'],capture_output=True,text=True)
data={}
for l in (r.stdout+r.stderr).splitlines():
    m=re.match(r'P(\d+) (.*)',l)
    if m: data.setdefault(int(m.group(1)),[]).append([float(x) for x in m.group(2).split()])
for k,rows in sorted(data.items()):
    rows.sort()
    print('==',pats[k], len(rows), 'v range', rows[0][0], rows[-1][0])
    # segments: group consecutive samples whose colour is affine in v
    seg=[rows[0]]
    def pr(a,b): print('   [%.4f..%.4f] (%.4f %.4f %.4f) -> (%.4f %.4f %.4f)'%(a[0],b[0],a[1],a[2],a[3],b[1],b[2],b[3]))
    start=rows[0]; prev=rows[0]; slope=None
    for r_ in rows[1:]:
        dv=r_[0]-prev[0]
        if dv<1e-6: prev=r_; continue
        s=[(r_[c]-prev[c])/dv for c in (1,2,3)]
        jump=any(abs(r_[c]-prev[c])>0.02 and abs(s[c-1])>5 for c in (1,2,3))
        if slope is not None and (jump or any(abs(s[c]-slope[c])>0.05*max(1,abs(slope[c])) for c in range(3))):
            pr(start,prev); start=r_; slope=None
        else:
            slope=s if slope is None else slope
        prev=r_
    pr(start,prev)
