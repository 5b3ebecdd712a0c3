#!/usr/bin/env python3
# A Triangle .poly boundary (closed loops) as a Gmsh .geo, for comparing with gmsh on the same
# boundary: every segment one line meshed as one element (Transfinite 2), point sizes the mean
# length of the point's segments, loops nested by depth into plane surfaces with holes.
#   tests/bench/poly_to_geo.py IN.poly OUT.geo && gmsh -2 -algo del2d -nt 1 OUT.geo -o OUT.msh
import sys, math
def read_poly(path):
    toks=[]
    for line in open(path):
        line=line.split('#')[0].split()
        if line: toks.append(line)
    i=0
    n=int(toks[i][0]); nattr=int(toks[i][2]); nmark=int(toks[i][3]); i+=1
    pts={}
    first=None
    for k in range(n):
        t=toks[i]; i+=1
        idx=int(t[0]); first = idx if first is None else first
        pts[idx]=(float(t[1]),float(t[2]))
    m=int(toks[i][0]); i+=1
    segs=[]
    for k in range(m):
        t=toks[i]; i+=1
        segs.append((int(t[1]),int(t[2])))
    return pts,segs
pts,segs=read_poly(sys.argv[1])
adj={}
for s,(a,b) in enumerate(segs):
    adj.setdefault(a,[]).append((b,s)); adj.setdefault(b,[]).append((a,s))
used=set(); loops=[]
for s0,(a,b) in enumerate(segs):
    if s0 in used: continue
    loop=[(a,b,s0)]; used.add(s0); cur=b
    while cur!=a:
        nxt=[(v,s) for v,s in adj[cur] if s not in used]
        v,s=nxt[0]; used.add(s); loop.append((cur,v,s)); cur=v
    loops.append(loop)
def area(loop):
    return 0.5*sum(pts[u][0]*pts[v][1]-pts[v][0]*pts[u][1] for u,v,s in loop)
def inside(p, loop):
    c=False
    for u,v,s in loop:
        (x1,y1),(x2,y2)=pts[u],pts[v]
        if (y1>p[1])!=(y2>p[1]) and p[0] < (x2-x1)*(p[1]-y1)/(y2-y1)+x1: c=not c
    return c
# nesting depth decides outer/hole
depth=[sum(inside(pts[l[0][0]],o) for o in loops if o is not l) for l in loops]
size={}
for a,b in segs:
    d=math.dist(pts[a],pts[b])
    for v in (a,b): size.setdefault(v,[]).append(d)
out=open(sys.argv[2],'w')
for v,p in pts.items():
    out.write("Point(%d) = {%.17g, %.17g, 0, %.17g};\n"%(v,p[0],p[1],sum(size.get(v,[1]))/len(size.get(v,[1]))))
ln=1
loopids=[]
for k,l in enumerate(loops):
    ids=[]
    for u,v,s in l:
        out.write("Line(%d) = {%d, %d};\n"%(ln,u,v)); ids.append(ln); ln+=1
    out.write("Curve Loop(%d) = {%s};\n"%(k+1,", ".join(map(str,ids))))
surf=1
for k,l in enumerate(loops):
    if depth[k]%2: continue
    holes=[j for j,h in enumerate(loops) if depth[j]==depth[k]+1 and inside(pts[h[0][0]], l)]
    out.write("Plane Surface(%d) = {%s};\n"%(surf,", ".join(str(x+1) for x in [k]+holes))); surf+=1
out.write("Transfinite Curve{1:%d} = 2;\nMesh.MeshSizeExtendFromBoundary = 1;\n"%(ln-1))
