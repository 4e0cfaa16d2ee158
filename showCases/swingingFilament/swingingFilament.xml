<?xml version="1.0" ?>
<!-- swingingFilament: the solid solver alone, no fluid (Huang, Shin & Sung 2007, section 4.1). A filament
     of length L pinned at its top swings under gravity; lengths in L, times in L/U.
     Any element can be overridden: swingingFilament swingingFilament.xml solid.Fr=5 -->
<scene showCase="swingingFilament">
    <solid>
        <Fr>10</Fr>                 <!-- g L / U^2 -->
        <bending>0</bending>        <!-- zeta* -->
        <tension>1000</tension>     <!-- phi*: stiff stretching, nearly inextensible -->
        <density>1</density>        <!-- rho* -->
        <scaling>structure</scaling> <!-- structure: phi* = phi / (drho U^2) (the paper's) | fluid -->
        <points>51</points>         <!-- Lagrangian points: spacing L/50 -->
        <angle>0.1</angle>          <!-- release angle from the vertical, in units of pi -->
    </solid>
    <numerics>
        <endTime>10</endTime>       <!-- in L/U: about 6 periods -->
        <timeStep>0.002</timeStep>  <!-- in L/U: the fluid step of the paper's flag at L/50 -->
        <scheme>implicit</scheme>   <!-- implicit | explicit (stable only below ds sqrt(drho / 2 phi)) -->
        <theta>0.5</theta>          <!-- implicit: 0.5 midpoint (no numerical damping) ... 1 backward Euler -->
        <linearSolver>ldlt</linearSolver> <!-- ldlt | lu | bicgstab -->
    </numerics>
    <output>
        <dir>results/swingingFilament</dir>
        <probeEvery>0.01</probeEvery>  <!-- L/U between free-end samples -->
    </output>
</scene>
