"""A closed box [-1, 1] x [-1, 1] x [-0.5, 0.5] with a slit of width W cut
from its face y = 1 down to y = 0 (the walls at x = +-W/2), written as OFF
with outward triangles:

    python3 make_slot_box.py 0.01 slot_box.off
"""
import sys
w=float(sys.argv[1])/2
P=[(-1,-1),(1,-1),(1,0),(1,1),(w,1),(w,0),(-w,0),(-w,1),(-1,1),(-1,0)]
n=len(P)
V=[(x,y,-0.5) for x,y in P]+[(x,y,0.5) for x,y in P]
caps=[(0,1,2),(0,2,5),(0,5,6),(0,6,9),(5,2,3),(5,3,4),(9,6,7),(9,7,8)]
T=[]
for a,b,c in caps:
    T.append((a,c,b))          # bottom, normal -z
    T.append((a+n,b+n,c+n))    # top, +z
for i in range(n):
    j=(i+1)%n
    T.append((i,j,j+n)); T.append((i,j+n,i+n))
with open(sys.argv[2],'w') as f:
    f.write("OFF\n%d %d 0\n"%(len(V),len(T)))
    for v in V: f.write("%g %g %g\n"%v)
    for t in T: f.write("3 %d %d %d\n"%t)
