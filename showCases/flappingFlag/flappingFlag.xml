<?xml version="1.0" ?>
<!-- flappingFlag: the paper's Case 1, a square flag of side L pinned at its leading edge in a uniform stream
     (Huang & Sung 2010). Lengths in L, times in L/U. Override any element: flappingFlag flag.tension=100
     The showCase's own default grid is the paper's: Eulerian L/25, Lagrangian L/50 (flag.pointsPerCell = 2),
     what a scene without <resolution> gets. This file sets 16 cells per L (lattice velocity 0.1) so that the
     README's first command finishes in about 10 minutes on 2 cores; numerics.resolution=25 gives the
     paper's grid (25 minutes), numerics.resolution=40 flag.pointsPerCell=1.25 the resolved run (docs/fsi.md). -->
<scene showCase="flappingFlag">
    <flow>
        <Re>200</Re>                    <!-- U L / nu -->
        <Fr>0</Fr>                      <!-- g L / U^2 -->
    </flow>
    <fluid>
        <lattice>D3Q27</lattice>
        <les>false</les>
    </fluid>
    <flag>
        <massRatio>1</massRatio>        <!-- rho* = drho / (rho_f L); 0 with scaling = fluid -->
        <tension>1000</tension>         <!-- phi* (Huang & Sung; the paper ran 100) -->
        <bending>1e-4</bending>         <!-- zeta* -->
        <scaling>structure</scaling>    <!-- structure (the paper's) | fluid -->
        <angle>0.1</angle>              <!-- initial inclination, units of pi -->
        <pointsPerCell>2</pointsPerCell><!-- Lagrangian points per dx -->
        <thickness>1</thickness>        <!-- marker thickness, dx -->
        <scheme>implicit</scheme>       <!-- implicit (theta scheme) | explicit (the paper's) -->
        <theta>0.6</theta>              <!-- 1/2: midpoint, undamped (unstable coupled); docs/fsi.md -->
    </flag>
    <coupling>
        <scheme>addedMass</scheme>      <!-- addedMass (stable) | staggered -->
        <addedMassFactor>4</addedMassFactor>
        <releaseTime>1</releaseTime>    <!-- L/U held at rest while the flow develops -->
    </coupling>
    <domain>
        <size>paper</size>              <!-- paper: [-L,4L]x[-2L,2L]x[-L,L] | large: [-2L,8L]x[-4L,4L]x[-2L,2L] -->
        <sponge>0.5</sponge>            <!-- viscosity sponge before the outlet, in L -->
    </domain>
    <ibm>
        <iterations>5</iterations>
        <kernel>peskin4</kernel>
        <forcing>guo</forcing>
        <warmStart>false</warmStart>    <!-- eq. 6 of the paper; a warm start drifts with dense markers -->
    </ibm>
    <numerics>
        <resolution>16</resolution>     <!-- cells per L; the showCase's default without it: 25 -->
        <latticeVelocity>0.1</latticeVelocity>
        <endTime>30</endTime>           <!-- L/U -->
        <settledFrom>0.4</settledFrom>  <!-- cycles counted over the last 60 % -->
    </numerics>
    <output>
        <dir>results/flappingFlag</dir>
        <probeEvery>0.02</probeEvery>   <!-- L/U -->
        <fieldsEvery>2</fieldsEvery>    <!-- L/U; 0: no fields -->
    </output>
</scene>
