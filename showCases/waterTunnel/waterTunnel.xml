<?xml version="1.0" ?>
<!-- waterTunnel: the paper's Case 2. A square sheet of business paper (the rag), clamped along its leading edge
     to a horizontal flagpole across the centre of a water tunnel, is released into the turbulent stream.
     Non-dimensional: lengths in the rag's length L = 48 mm, velocities in the tunnel's mean velocity
     U = 0.45 m/s, times in L/U = 0.1067 s. The paper's Table 3: Re = U L / nu = 21 600, Fr = g L / U^2 = 2.32,
     rho* = drho / (rho_f L) = 0.03, phi* = 100, zeta* = 1e-6, dx = 2 mm (L/24), dt = 1e-4 s; 9.1 m^3/h through
     a 75 mm x 75 mm section gives U = 0.45 m/s, and Re and Fr then fix L and U together (README.md).
     The paper's trick (a raised inertia): rag.inertialMassRatio=1 or 10.
     Every key: waterTunnel --help. -->
<scene showCase="waterTunnel">
    <flow>
        <Re>21600</Re>
        <Fr>2.32</Fr>                   <!-- g L / U^2 -->
        <gravityDirection>0 0 -1</gravityDirection>
    </flow>
    <fluid>
        <lattice>D3Q27</lattice>
        <les>true</les>                 <!-- Smagorinsky, the paper's: the molecular tau is 0.5000094 -->
        <smagorinsky>0.14</smagorinsky>
    </fluid>
    <ibm>
        <forcing>direct</forcing>       <!-- the paper's eq. 5 (Guo forcing is refused with LES) -->
        <iterations>5</iterations>
    </ibm>
    <domain>
        <shape>box</shape>
        <lower>-3 -0.78125 -0.78125</lower> <!-- 75 mm x 75 mm section, 3 L upstream of the pole -->
        <upper>22 0.78125 0.78125</upper>   <!-- 22 L downstream: the rag, carried at about 0.9 U, stays in for 2 s -->
        <xMin>velocity</xMin>
        <xMax>pressure</xMax>
        <yMin>noSlip</yMin>             <!-- the tunnel's walls -->
        <yMax>noSlip</yMax>
        <zMin>noSlip</zMin>
        <zMax>noSlip</zMax>
        <inflow>1 0 0</inflow>          <!-- a uniform inflow at U -->
        <sponge>1</sponge>
    </domain>
    <pole>
        <kind>cylinder</kind>
        <diameter>0.2083</diameter>     <!-- 10 mm -->
        <length>1.1</length>            <!-- 53 mm of the 75 mm section: the kernel stays 3 cells off the walls -->
        <centre>0 0 0</centre>
        <axis>0 1 0</axis>
        <retraction>0.6</retraction>    <!-- the retracted wall (docs/method.md) -->
    </pole>
    <rag>
        <kind>sheet</kind>
        <length>1</length>              <!-- 48 mm along the stream -->
        <width>1</width>                <!-- 48 mm across -->
        <origin>0.264 -0.5 0</origin>   <!-- the clamped edge 7.7 mm behind the pole's surface: clear of the contact distance -->
        <e1>1 0 0</e1>
        <e2>0 1 0</e2>                  <!-- horizontal -->
        <massRatio>0.03</massRatio>     <!-- rho*: the weight (and, unless inertialMassRatio is set, the inertia) -->
        <tension>100</tension>          <!-- phi* -->
        <bending>1e-6</bending>         <!-- zeta* -->
        <edges>
            <iMin>clamped</iMin>
        </edges>
        <holdUntil>1</holdUntil>        <!-- L/U: held at rest while the flow develops around it -->
        <releaseTime>2</releaseTime>    <!-- L/U: clamped and flapping until 0.21 s, then let go -->
    </rag>
    <contact>
        <enabled>true</enabled>         <!-- the rag against the pole -->
    </contact>
    <numerics>
        <resolution>24</resolution>     <!-- cells per L: dx = 2 mm -->
        <latticeVelocity>0.0225</latticeVelocity> <!-- dt = 1e-4 s at 24 cells per L -->
        <endTime>20.75</endTime>        <!-- L/U: 2 s after the release -->
        <settledFrom>0.1</settledFrom>
    </numerics>
    <output>
        <dir>results/waterTunnel</dir>
        <probeEvery>0.05</probeEvery>   <!-- L/U -->
        <fluidEvery>0.5</fluidEvery>
        <fieldsEvery>0</fieldsEvery>
        <sliceAxis>y</sliceAxis>        <!-- the vertical mid-plane, as the paper's Figure 5 -->
        <slicePosition>0</slicePosition>
        <sliceTimes>2 6.7 11.4 20.75</sliceTimes> <!-- release, +0.5 s, +1 s, +2 s -->
    </output>
</scene>
