<?xml version="1.0" ?>
<!-- flowPastObstacle: uniform flow past an immersed-boundary obstacle (multi-direct forcing). Lengths in
     the obstacle diameter D, times in D/U. Override any element: flowPastObstacle scene.xml flow.Re=100 -->
<scene showCase="flowPastObstacle">
    <flow>
        <Re>20</Re>                     <!-- U D / nu -->
        <perturbation>0</perturbation>  <!-- initial transverse velocity in the near wake, in U -->
    </flow>
    <fluid>
        <lattice>D3Q19</lattice>
        <les>false</les>
    </fluid>
    <obstacle>
        <shape>cylinder</shape>         <!-- cylinder (across a periodic span) | sphere | stl | impeller -->
        <retraction>0</retraction>      <!-- markers this many dx inside the surface (cylinder, sphere); the
                                             diffuse wall sits about 0.85 dx out (peskin4, docs/ibm.md) -->
        <solidCore>false</solidCore>    <!-- true: hold the nodes inside the markers that no kernel reaches at
                                             rest, which stops the flow through the single marker shell
                                             (cylinder, sphere; docs/ibm.md, session 8) -->
        <!-- shape stl: <file>cube.stl</file> (from the working directory, else beside this file) and
             <stlLength>0</stlLength> (file units that make one D; 0: the largest bounding-box extent) -->
    </obstacle>
    <domain>
        <upstream>8</upstream>          <!-- D -->
        <downstream>16</downstream>     <!-- D -->
        <width>20</width>               <!-- D: blockage 5 % -->
        <span>4</span>                  <!-- cylinder span, cells -->
        <lateral>velocity</lateral>     <!-- velocity (far field U) | periodic | pressure (density 1: the
                                             displaced fluid may leave sideways; pair it with
                                             absorbingMemory; 10 D from the axis it lets out too much
                                             and slows the approach flow: docs/ibm.md, session 10) -->
        <farField>uniform</farField>    <!-- what the inflow and velocity lateral faces impose: uniform (U) |
                                             oseen (U plus the source flow of the running drag, the
                                             body's own far field: docs/ibm.md, session 11) -->
        <outlet>outflow</outlet>        <!-- outflow (zero gradient) | pressure (fixed density; use a sponge) -->
        <sponge>0</sponge>              <!-- viscosity sponge before the outlet, D -->
        <absorbing>0</absorbing>        <!-- absorbing layers on the inflow, lateral and outflow faces, D; use 2
                                             for shedding (Re >= 50): without them the faces reflect the
                                             wake's pressure waves into standing waves that lock the
                                             shedding (docs/ibm.md, session 8) -->
        <absorbingMemory>0</absorbingMemory> <!-- D/U; 0: the layers relax toward the free stream; > 0:
                                             toward each node's running mean over this time, which
                                             leaves a steady far field free (use 5) -->
    </domain>
    <ibm>
        <iterations>5</iterations>
        <kernel>peskin4</kernel>        <!-- peskin4 | cosine4 | roma3 | hat2 -->
        <forcing>guo</forcing>          <!-- guo | direct (eq. 5 of the paper) -->
        <spacing>1</spacing>            <!-- marker spacing, lattice spacings -->
    </ibm>
    <numerics>
        <resolution>10</resolution>     <!-- cells per D -->
        <latticeVelocity>0.05</latticeVelocity>
        <endTime>40</endTime>           <!-- D/U -->
        <settledFrom>0.5</settledFrom>  <!-- means over the last half -->
    </numerics>
    <output>
        <dir>results/flowPastObstacle</dir>
        <diagnosticsEvery>0.05</diagnosticsEvery>
    </output>
</scene>
