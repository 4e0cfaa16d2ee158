<?xml version="1.0" ?>
<!-- obstacleChannel: the demo scene. Channel flow past a bounce-back obstacle, lengths in units of the
     obstacle size D, times in D/U. Any element can be overridden: obstacleChannel scene.xml flow.Re=60 -->
<scene showCase="obstacleChannel">
    <flow>
        <Re>40</Re>                 <!-- U D / nu -->
    </flow>
    <fluid>
        <lattice>D3Q19</lattice>    <!-- D3Q19 | D3Q27 -->
        <les>false</les>            <!-- Smagorinsky LES only when asked for -->
        <smagorinsky>0.14</smagorinsky>
    </fluid>
    <domain>
        <size>12 4 4</size>         <!-- length, width, height, in D -->
        <lateral>noSlip</lateral>   <!-- noSlip | freeSlip | periodic | velocity (far-field U) -->
    </domain>
    <obstacle>
        <shape>cylinder</shape>     <!-- cylinder (axis z, across the height) | sphere | box -->
        <center>3 2 2</center>      <!-- in D -->
    </obstacle>
    <numerics>
        <resolution>8</resolution>  <!-- cells per D -->
        <latticeVelocity>0.05</latticeVelocity>
        <endTime>20</endTime>       <!-- in D/U -->
    </numerics>
    <output>
        <dir>results/obstacleChannel</dir>
        <fieldsEvery>5</fieldsEvery>        <!-- D/U between HDF5 field outputs; 0: none -->
        <diagnosticsEvery>0.25</diagnosticsEvery>  <!-- D/U between energy samples -->
    </output>
</scene>
