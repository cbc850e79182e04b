#!/usr/bin/env python3
# One-off parity check for tests/test_post_iso18571.cpp (MatchesIndependentNumpyImplementation):
# a plain NumPy ISO/TS 18571 scorer written from physics-digest §8.1, with a full DTW cost
# matrix and numpy.argmin back-tracking (vertical, horizontal, diagonal). Not registered
# with CTest. Run: /usr/bin/python3 tests/scripts/iso18571_numpy_check.py
import numpy as np
def rate(T, C, dt=1e-4):
    N=len(T)
    tn=np.max(np.abs(T)); di=0.05*tn; do=0.5*tn; d=np.abs(T-C)
    ci=((do-d)/(do-di))**2; ci[d<di]=1; ci[d>do]=0; Z=ci.sum()/N
    W=int(np.floor(N*0.2)+1)
    best=np.corrcoef(T,C)[0,1]; n=0; Ts,Cs=T,C
    for m in range(1,W):
        l=np.corrcoef(T[:-m],C[m:])[0,1]
        if l>best: best=l; n=m; Ts,Cs=T[:-m],C[m:]
        r=np.corrcoef(T[m:],C[:-m])[0,1]
        if r>best: best=r; n=-m; Ts,Cs=T[m:],C[:-m]
    thr=N*0.2
    EP=1.0 if n==0 else (0.0 if abs(n)>=thr else (thr-abs(n))/thr)
    x=Cs; y=Ts; k=len(x); rad=min(k,max(1,int(np.ceil(0.1*k))))
    cost=(x[:,None]-y[None,:])**2
    I=np.arange(k); cost[np.abs(I[:,None]-I[None,:])>=rad]=np.inf
    D=np.full((k,k),np.inf); D[0,0]=cost[0,0]
    for i in range(k):
        for j in range(max(0,i-rad+1),min(k,i+rad)):
            if i==0 and j==0: continue
            c=[]
            if i>0: c.append(D[i-1,j])
            if j>0: c.append(D[i,j-1])
            if i>0 and j>0: c.append(D[i-1,j-1])
            D[i,j]=cost[i,j]+min(c)
    i=j=k-1; path=[(i,j)]
    while i>0 or j>0:
        c=[]
        if i>0: c.append((D[i-1,j],i-1,j))
        if j>0: c.append((D[i,j-1],i,j-1))
        if i>0 and j>0: c.append((D[i-1,j-1],i-1,j-1))
        _,i,j=c[int(np.argmin([q[0] for q in c]))]; path.append((i,j))
    p=np.array(path); cw=x[p[:,0]]; tw=y[p[:,1]]
    em=np.abs(cw-tw).sum()/np.abs(tw).sum()
    EM=1.0 if em==0 else (0.0 if em>0.5 else (0.5-em)/0.5)
    def sl(v):
        g=np.gradient(v,dt); s=np.zeros(len(g))
        for idx,nr in enumerate([1,3,5,7]):
            s[idx]=g[:nr].sum()/nr; s[-idx-1]=g[-nr:].sum()/nr
        s[4:-4]=np.convolve(g,np.ones(9)/9,mode='valid'); return s
    a=sl(Cs); b=sl(Ts); es=np.abs(a-b).sum()/np.abs(b).sum()
    ES=1.0 if es<=0 else (0.0 if es>=2 else (2-es)/2)
    R=0.4*Z+0.2*EP+0.2*EM+0.2*ES
    return R,Z,EP,EM,ES,n,em,es
kN=1001; dt=1e-4
def g(t): return 30*np.exp(-((t-0.04)/0.012)**2)-10*np.exp(-((t-0.07)/0.01)**2)
def curve(lag=0,scale=1.0): return scale*g((np.arange(kN)-lag)*dt)
def noisy(y,amp):
    s=12345; out=y.copy(); M=2**64
    for i in range(len(out)):
        s=(s*6364136223846793005+1442695040888963407)%M
        out[i]+=amp*(2.0*(s>>11)/9007199254740992.0-1.0)
    return out
T=curve()
for name,C in [("scale1.1",curve(0,1.1)),("scale1.3",curve(0,1.3)),("lag50",curve(50)),("noise5",noisy(T,1.5)),("mix",noisy(curve(20,1.2),0.6))]:
    print(name, " ".join(f"{v:.12g}" for v in rate(T,C)))
