<mujoco model="mjxbite_head">
  <compiler angle="radian"/>

  <option timestep="0.001" integrator="discrete" solver="CG" iterations="50"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>

  <worldbody>
    <body name="head_0" pos="-0.191221 -0.0115632 0.0633024">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_11" size="0.0015" group="4"/>
    </body>
    <body name="head_1" pos="-0.183533 -0.0140323 0.122047">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_2" pos="-0.183433 0.0347332 0.0745302">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_3" pos="-0.166105 -0.0267744 0.0137609">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_3" size="0.0015" group="4"/>
    </body>
    <body name="head_4" pos="-0.163311 0.0355547 0.01885">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_5" pos="-0.158865 -0.0180717 -0.0214762">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_6" pos="-0.15515 0.00723808 -0.119939">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_173" size="0.0015" group="4"/>
    </body>
    <body name="head_7" pos="-0.154748 0.00526 -0.08374">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_8" pos="-0.153891 -0.0206625 -0.0688635">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_123" size="0.0015" group="4"/>
    </body>
    <body name="head_9" pos="-0.153686 0.011635 -0.07299">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_119" size="0.0015" group="4"/>
    </body>
    <body name="head_10" pos="-0.153581 0.0132159 -0.0540403">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_110" size="0.0015" group="4"/>
    </body>
    <body name="head_11" pos="-0.152697 0.0154479 -0.0795594">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_126" size="0.0015" group="4"/>
    </body>
    <body name="head_12" pos="-0.151581 0.00323534 0.163572">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_6" size="0.0015" group="4"/>
    </body>
    <body name="head_13" pos="-0.151528 0.0507221 0.122775">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_14" pos="-0.15074 0.0212224 -0.0987376">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_15" pos="-0.150725 0.02126 -0.09074">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_16" pos="-0.150725 0.02126 -0.06674">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_117" size="0.0015" group="4"/>
    </body>
    <body name="head_17" pos="-0.150725 0.02126 -0.05274">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_111" size="0.0015" group="4"/>
    </body>
    <body name="head_18" pos="-0.150482 -0.0610003 0.0699718">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_5" size="0.0015" group="4"/>
    </body>
    <body name="head_19" pos="-0.149841 -0.0274636 -0.11998">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_174" size="0.0015" group="4"/>
    </body>
    <body name="head_20" pos="-0.149405 0.0369146 -0.0049615">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_21" pos="-0.148463 0.0262512 -0.119864">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_175" size="0.0015" group="4"/>
    </body>
    <body name="head_22" pos="-0.147379 -0.0303466 -0.0288715">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_120" size="0.0015" group="4"/>
    </body>
    <body name="head_23" pos="-0.145909 0.03012 -0.10224">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_24" pos="-0.14585 0.0312042 -0.0323134">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_115" size="0.0015" group="4"/>
    </body>
    <body name="head_25" pos="-0.14581 0.0540686 0.0266898">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_26" pos="-0.139144 -0.0510713 0.14397">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_7" size="0.0015" group="4"/>
    </body>
    <body name="head_27" pos="-0.137485 0.0417933 -0.0532745">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_118" size="0.0015" group="4"/>
    </body>
    <body name="head_28" pos="-0.134629 -0.0451528 -0.0241041">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_144" size="0.0015" group="4"/>
    </body>
    <body name="head_29" pos="-0.134528 -0.0574446 0.0111226">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_14" size="0.0015" group="4"/>
    </body>
    <body name="head_30" pos="-0.132331 -0.0471482 -0.120268">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_176" size="0.0015" group="4"/>
    </body>
    <body name="head_31" pos="-0.126732 0.0466499 -0.075792">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_128" size="0.0015" group="4"/>
    </body>
    <body name="head_32" pos="-0.1202 0.0565755 -0.0127993">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_150" size="0.0015" group="4"/>
    </body>
    <body name="head_33" pos="-0.118078 -0.054446 -0.0260095">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_143" size="0.0015" group="4"/>
    </body>
    <body name="head_34" pos="-0.11485 0.0575164 -0.119987">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_177" size="0.0015" group="4"/>
    </body>
    <body name="head_35" pos="-0.111256 -0.0534791 -0.0714041">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_36" pos="-0.109045 -0.0537739 -0.101484">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_37" pos="-0.106767 -0.0147429 0.177659">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_38" pos="-0.101811 0.0757452 0.0676768">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_39" pos="-0.100076 -0.0766498 0.0904307">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_15" size="0.0015" group="4"/>
    </body>
    <body name="head_40" pos="-0.0979792 0.0395711 0.170321">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_26" size="0.0015" group="4"/>
    </body>
    <body name="head_41" pos="-0.0978487 -0.0250494 -0.00400849">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_124" size="0.0015" group="4"/>
    </body>
    <body name="head_42" pos="-0.0948413 -0.0547708 -0.118749">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_178" size="0.0015" group="4"/>
    </body>
    <body name="head_43" pos="-0.0957756 -0.0546878 -0.107411">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_44" pos="-0.09474 -0.0547479 -0.06774">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_156" size="0.0015" group="4"/>
    </body>
    <body name="head_45" pos="-0.0946791 -0.0547409 -0.078115">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_46" pos="-0.0939296 0.0723099 0.116404">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_18" size="0.0015" group="4"/>
    </body>
    <body name="head_47" pos="-0.09274 -0.0545187 -0.07174">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_162" size="0.0015" group="4"/>
    </body>
    <body name="head_48" pos="-0.09274 -0.05274 -0.12">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_179" size="0.0015" group="4"/>
    </body>
    <body name="head_49" pos="-0.0924367 0.0233718 0.0102766">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_82" size="0.0015" group="4"/>
    </body>
    <body name="head_50" pos="-0.0889685 0.0262982 -0.00810244">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_122" size="0.0015" group="4"/>
    </body>
    <body name="head_51" pos="-0.08874 -0.00074 0.0112741">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_84" size="0.0015" group="4"/>
    </body>
    <body name="head_52" pos="-0.0875115 -0.053441 -0.0980909">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_53" pos="-0.0841429 -0.0428454 0.161305">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_54" pos="-0.0824613 0.0534376 -0.0822048">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_55" pos="-0.08224 -0.0520447 -0.09099">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_56" pos="-0.0818053 -0.00193715 0.183633">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_57" pos="-0.080413 -0.0516819 -0.119966">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_180" size="0.0015" group="4"/>
    </body>
    <body name="head_58" pos="-0.07874 -0.0507248 -0.09774">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_59" pos="-0.0780954 0.0659969 0.0167613">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_148" size="0.0015" group="4"/>
    </body>
    <body name="head_60" pos="-0.0776127 -0.0514611 -0.0537681">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_155" size="0.0015" group="4"/>
    </body>
    <body name="head_61" pos="-0.0772953 -0.0608904 0.142371">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_62" pos="-0.0744188 0.0496187 -0.11998">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_181" size="0.0015" group="4"/>
    </body>
    <body name="head_63" pos="-0.07174 -0.01674 0.0118463">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_23" size="0.0015" group="4"/>
    </body>
    <body name="head_64" pos="-0.0710622 0.0505168 -0.0517915">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_146" size="0.0015" group="4"/>
    </body>
    <body name="head_65" pos="-0.0687507 0.04526 -0.10374">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_66" pos="-0.0662718 0.0431831 -0.0951314">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_67" pos="-0.0682983 -0.0445961 -0.107959">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_68" pos="-0.066115 -0.0217896 0.00916349">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_91" size="0.0015" group="4"/>
    </body>
    <body name="head_69" pos="-0.0641087 0.0415941 -0.10874">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_70" pos="-0.06299 -0.01874 0.0112741">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_87" size="0.0015" group="4"/>
    </body>
    <body name="head_71" pos="-0.0614787 -0.0716467 0.0878489">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_21" size="0.0015" group="4"/>
    </body>
    <body name="head_72" pos="-0.0586706 -0.0684379 0.0414943">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_79" size="0.0015" group="4"/>
    </body>
    <body name="head_73" pos="-0.057252 0.053179 0.140352">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_25" size="0.0015" group="4"/>
    </body>
    <body name="head_74" pos="-0.0561038 -0.015767 0.0118277">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_86" size="0.0015" group="4"/>
    </body>
    <body name="head_75" pos="-0.0555176 -0.0351101 -0.0873728">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_76" pos="-0.0534534 0.029862 -0.119947">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_182" size="0.0015" group="4"/>
    </body>
    <body name="head_77" pos="-0.0527403 0.0320238 -0.0824727">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_78" pos="-0.0514646 0.067961 0.091609">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_37" size="0.0015" group="4"/>
    </body>
    <body name="head_79" pos="-0.0514037 -0.0209708 -0.00376983">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_97" size="0.0015" group="4"/>
    </body>
    <body name="head_80" pos="-0.0511585 0.0267971 -0.120069">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_183" size="0.0015" group="4"/>
    </body>
    <body name="head_81" pos="-0.0502731 -0.018757 0.168104">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_82" pos="-0.0477613 0.0670885 0.0458123">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_32" size="0.0015" group="4"/>
    </body>
    <body name="head_83" pos="-0.0475126 -0.024128 -0.119913">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_184" size="0.0015" group="4"/>
    </body>
    <body name="head_84" pos="-0.044597 0.0391882 -0.0626601">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_157" size="0.0015" group="4"/>
    </body>
    <body name="head_85" pos="-0.0429346 -0.0624248 0.110938">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_50" size="0.0015" group="4"/>
    </body>
    <body name="head_86" pos="-0.0431768 -0.0412851 0.147186">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_68" size="0.0015" group="4"/>
    </body>
    <body name="head_87" pos="-0.0416106 0.00775927 -0.0881425">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_88" pos="-0.0393617 -0.0574318 -0.0224951">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_154" size="0.0015" group="4"/>
    </body>
    <body name="head_89" pos="-0.0372363 -0.0621363 0.0285086">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_78" size="0.0015" group="4"/>
    </body>
    <body name="head_90" pos="-0.0360673 0.0214867 -0.0745233">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_169" size="0.0015" group="4"/>
    </body>
    <body name="head_91" pos="-0.034799 0.0589407 -0.00518941">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_151" size="0.0015" group="4"/>
    </body>
    <body name="head_92" pos="-0.03274 -0.0187692 0.01126">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_96" size="0.0015" group="4"/>
    </body>
    <body name="head_93" pos="-0.0324407 -0.000765285 0.165064">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_94" pos="-0.03215 0.0426097 0.139738">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_42" size="0.0015" group="4"/>
    </body>
    <body name="head_95" pos="-0.0314389 -0.0403611 0.137146">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_65" size="0.0015" group="4"/>
    </body>
    <body name="head_96" pos="-0.0247422 0.0416584 0.129385">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_41" size="0.0015" group="4"/>
    </body>
    <body name="head_97" pos="-0.0245492 -0.015168 -0.0682249">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_166" size="0.0015" group="4"/>
    </body>
    <body name="head_98" pos="-0.0210753 0.0471989 -0.031403">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_167" size="0.0015" group="4"/>
    </body>
    <body name="head_99" pos="-0.0203103 -0.0237041 0.00413572">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_100" pos="-0.0188768 -0.037935 0.125999">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_39" size="0.0015" group="4"/>
    </body>
    <body name="head_101" pos="-0.0154613 -0.047785 0.0977698">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_45" size="0.0015" group="4"/>
    </body>
    <body name="head_102" pos="-0.0139338 -0.0189791 0.010957">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_103" pos="-0.0126737 -0.0369975 -0.036988">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_163" size="0.0015" group="4"/>
    </body>
    <body name="head_104" pos="-0.0121416 0.0491904 0.0909631">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_105" pos="-0.011722 0.0164863 -0.0563424">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_161" size="0.0015" group="4"/>
    </body>
    <body name="head_106" pos="-0.0102419 -0.0175608 0.0115682">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_105" size="0.0015" group="4"/>
    </body>
    <body name="head_107" pos="-0.00895784 -0.018943 0.131068">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_67" size="0.0015" group="4"/>
    </body>
    <body name="head_108" pos="-0.00878277 -0.00347091 -0.0540863">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_165" size="0.0015" group="4"/>
    </body>
    <body name="head_109" pos="-0.00647456 0.0414341 -0.010219">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_170" size="0.0015" group="4"/>
    </body>
    <body name="head_110" pos="-0.00633682 0.0307441 0.112003">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_61" size="0.0015" group="4"/>
    </body>
    <body name="head_111" pos="-0.0058921 0.0412282 0.0685857">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_38" size="0.0015" group="4"/>
    </body>
    <body name="head_112" pos="-0.00301939 0.0128165 0.125684">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_81" size="0.0015" group="4"/>
    </body>
    <body name="head_113" pos="-0.000932694 -0.0262481 0.104746">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_64" size="0.0015" group="4"/>
    </body>
    <body name="head_114" pos="-0.000790852 -0.00502421 -0.0414026">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_164" size="0.0015" group="4"/>
    </body>
    <body name="head_115" pos="0.000178397 0.0311094 0.0181871">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_108" size="0.0015" group="4"/>
    </body>
    <body name="head_116" pos="0.00206345 -0.0354254 -0.00783935">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_117" pos="0.00363466 -0.0276741 0.00268395">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_118" pos="0.00497028 0.0217265 0.049511">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_106" size="0.0015" group="4"/>
    </body>
    <body name="head_119" pos="0.00558408 -0.0221256 -0.0117039">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_120" pos="0.00623156 -0.0159662 0.0132414">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_121" pos="0.00726505 0.0271742 0.00818364">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_122" pos="0.00728951 0.0179871 -0.0128722">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_168" size="0.0015" group="4"/>
    </body>
    <body name="head_123" pos="0.00783368 0.00564469 0.0843663">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_76" size="0.0015" group="4"/>
    </body>
    <body name="head_124" pos="0.00827015 0.00334432 0.0121767">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_125" pos="0.00834055 -0.012434 0.0773907">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_69" size="0.0015" group="4"/>
    </body>
    <body name="head_126" pos="-0.126317 -0.00918941 -0.119996">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_131" size="0.0015" group="4"/>
    </body>
    <body name="head_127" pos="-0.0630398 0.0574598 0.128071">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_22" size="0.0015" group="4"/>
    </body>
    <body name="head_128" pos="0.00727719 0.0226161 -0.00226299">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_171" size="0.0015" group="4"/>
    </body>
    <body name="head_129" pos="-0.0948557 -0.0578566 0.143097">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_8" size="0.0015" group="4"/>
    </body>
    <body name="head_130" pos="-0.0036341 0.0182055 -0.0259996">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_160" size="0.0015" group="4"/>
    </body>
    <body name="head_131" pos="-0.0911927 0.0357816 -0.119969">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_133" size="0.0015" group="4"/>
    </body>
    <body name="head_132" pos="-0.0604924 0.0238395 -0.00951349">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_88" size="0.0015" group="4"/>
    </body>
    <body name="head_133" pos="-0.0894793 0.0495552 -0.114364">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_136" size="0.0015" group="4"/>
    </body>
    <body name="head_134" pos="-0.00420093 0.0304044 0.0917176">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_135" pos="-0.0117555 0.00350541 0.0336385">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_103" size="0.0015" group="4"/>
    </body>
    <body name="head_136" pos="-0.0566821 -0.00127929 0.174195">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_137" pos="0.00830332 -0.00206669 0.0348756">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_138" pos="-0.107742 0.00101205 -0.0456604">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_109" size="0.0015" group="4"/>
    </body>
    <body name="head_139" pos="-0.0075805 0.0310034 0.108324">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_62" size="0.0015" group="4"/>
    </body>
    <body name="head_140" pos="-0.0169678 0.00586035 0.144308">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_141" pos="-0.0918003 0.0513882 -0.111864">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_137" size="0.0015" group="4"/>
    </body>
    <body name="head_142" pos="-0.0680035 0.0177595 0.010767">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_34" size="0.0015" group="4"/>
    </body>
    <body name="head_143" pos="-0.0188517 0.0209094 0.0550849">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_33" size="0.0015" group="4"/>
    </body>
    <body name="head_144" pos="-0.0831345 -0.0232552 0.172019">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_145" pos="-0.060644 -0.000800387 0.0429333">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_17" size="0.0015" group="4"/>
    </body>
    <body name="head_146" pos="-0.0803597 -0.020108 0.170908">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_147" pos="-0.0716905 -0.0385334 0.0148585">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_13" size="0.0015" group="4"/>
    </body>
    <body name="head_148" pos="-0.0215336 -0.0356655 0.039411">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_72" size="0.0015" group="4"/>
    </body>
    <body name="head_149" pos="-0.0643887 0.0466602 -0.0724669">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_153" size="0.0015" group="4"/>
    </body>
    <body name="head_150" pos="-0.119984 -0.0463474 -0.116854">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_185" size="0.0015" group="4"/>
    </body>
    <body name="head_151" pos="0.00270965 0.00903067 0.103873">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_152" pos="-0.125626 -0.0488138 -0.11633">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_186" size="0.0015" group="4"/>
    </body>
    <body name="head_153" pos="-0.134194 -0.000816228 -0.0966521">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_130" size="0.0015" group="4"/>
    </body>
    <body name="head_154" pos="-0.0319907 0.0257201 0.0091063">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_89" size="0.0015" group="4"/>
    </body>
    <body name="head_155" pos="-0.0234292 -0.0527838 0.0799832">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_44" size="0.0015" group="4"/>
    </body>
    <body name="head_156" pos="-0.0136035 -0.0217308 -0.00902457">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_172" size="0.0015" group="4"/>
    </body>
    <body name="head_157" pos="-0.0865166 -0.00837527 0.172377">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_158" pos="-0.140147 -0.0385243 -0.0749641">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_159" pos="-0.0962804 0.053889 -0.119984">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_187" size="0.0015" group="4"/>
    </body>
    <body name="head_160" pos="-0.0818399 -0.0600878 0.142578">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_161" pos="-0.0802949 -0.0311398 -0.0663398">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_121" size="0.0015" group="4"/>
    </body>
    <body name="head_162" pos="-0.045353 -0.0226955 0.0911645">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_19" size="0.0015" group="4"/>
    </body>
    <body name="head_163" pos="-0.115479 -0.0306593 -0.0953216">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_164" pos="-0.0801429 -0.0628603 0.135879">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_165" pos="-0.115976 0.00472308 0.0254807">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_1" size="0.0015" group="4"/>
    </body>
    <body name="head_166" pos="-0.115772 -0.00324183 0.147055">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_4" size="0.0015" group="4"/>
    </body>
    <body name="head_167" pos="-0.0720176 0.0241651 0.00988127">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_35" size="0.0015" group="4"/>
    </body>
    <body name="head_168" pos="-0.00680867 -0.0233102 -0.00308035">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_169" pos="-0.0754788 -0.0444675 0.138936">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_12" size="0.0015" group="4"/>
    </body>
    <body name="head_170" pos="-0.000407953 -0.0371662 0.00662099">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_171" pos="-0.12453 -0.0409813 -0.107953">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_172" pos="-0.0673905 0.0425047 -0.0821429">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_173" pos="-0.0672683 0.0430648 -0.0796887">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_159" size="0.0015" group="4"/>
    </body>
    <body name="head_174" pos="-0.0907008 -0.0353266 -0.0897125">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_175" pos="-0.0814212 -0.0520666 -0.0784833">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_176" pos="-0.0276954 -0.00454256 -0.010423">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_145" size="0.0015" group="4"/>
    </body>
    <body name="head_177" pos="-0.0999795 -0.00113456 0.178584">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_178" pos="-0.0967037 -0.00630022 0.0842521">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_9" size="0.0015" group="4"/>
    </body>
    <body name="head_179" pos="-0.0912959 0.0277908 0.122824">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_10" size="0.0015" group="4"/>
    </body>
    <body name="head_180" pos="-0.0996328 0.0160997 -0.0986628">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_129" size="0.0015" group="4"/>
    </body>
    <body name="head_181" pos="-0.0696529 -0.00457575 0.0115219">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_83" size="0.0015" group="4"/>
    </body>
    <body name="head_182" pos="-0.0143699 0.0280189 0.127478">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_55" size="0.0015" group="4"/>
    </body>
    <body name="head_183" pos="-0.00671874 0.0416212 0.00817429">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_184" pos="-0.144743 0.0168521 0.00100017">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_185" pos="-0.0812265 0.0361644 -0.072229">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_127" size="0.0015" group="4"/>
    </body>
    <body name="head_186" pos="-0.00862872 -0.00415614 0.0120477">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_104" size="0.0015" group="4"/>
    </body>
    <body name="head_187" pos="-0.0139527 0.0175555 0.117688">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_57" size="0.0015" group="4"/>
    </body>
    <body name="head_188" pos="-0.0271479 0.0442549 0.127545">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_40" size="0.0015" group="4"/>
    </body>
    <body name="head_189" pos="-0.060875 -0.0285235 0.0254019">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_20" size="0.0015" group="4"/>
    </body>
    <body name="head_190" pos="-0.0791646 -0.033932 0.161216">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_191" pos="-0.0500584 -0.0112258 0.0246925">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_30" size="0.0015" group="4"/>
    </body>
    <body name="head_192" pos="-0.0101312 -0.0440258 0.0656489">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_53" size="0.0015" group="4"/>
    </body>
    <body name="head_193" pos="-0.0730155 -0.00699644 0.179048">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_194" pos="-0.0708508 0.020753 0.0317984">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_31" size="0.0015" group="4"/>
    </body>
    <body name="head_195" pos="-0.0569921 0.0208319 0.0659369">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_16" size="0.0015" group="4"/>
    </body>
    <body name="head_196" pos="-0.0771215 0.0282928 -0.108848">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_134" size="0.0015" group="4"/>
    </body>
    <body name="head_197" pos="-0.0790411 -0.0328043 -0.108312">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_198" pos="-0.0831179 -0.052334 -0.112957">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_188" size="0.0015" group="4"/>
    </body>
    <body name="head_199" pos="-0.103473 0.0440887 -0.119947">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_135" size="0.0015" group="4"/>
    </body>
    <body name="head_200" pos="0.00372163 0.0291773 0.0132667">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_201" pos="-0.0512688 0.0266692 -0.00165862">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_85" size="0.0015" group="4"/>
    </body>
    <body name="head_202" pos="-0.0583016 -0.0312752 0.160458">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_203" pos="-0.022553 -0.0368914 0.0757421">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_43" size="0.0015" group="4"/>
    </body>
    <body name="head_204" pos="-0.0268937 0.00883407 0.0115715">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_101" size="0.0015" group="4"/>
    </body>
    <body name="head_205" pos="-0.153763 -0.00202921 -0.0693805">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_116" size="0.0015" group="4"/>
    </body>
    <body name="head_206" pos="-0.0092305 -0.041008 0.0687961">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_51" size="0.0015" group="4"/>
    </body>
    <body name="head_207" pos="-0.0150966 -0.0245006 0.00365451">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_208" pos="0.00740758 0.02132 0.00930059">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_209" pos="-0.0357752 -0.0223302 0.000183363">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_98" size="0.0015" group="4"/>
    </body>
    <body name="head_210" pos="-0.157629 0.00164583 -0.0340567">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_114" size="0.0015" group="4"/>
    </body>
    <body name="head_211" pos="-0.0628335 0.0150153 -0.0755769">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_132" size="0.0015" group="4"/>
    </body>
    <body name="head_212" pos="-0.0739122 -0.0606262 0.139996">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_213" pos="-0.0957051 -0.0134866 0.174384">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_214" pos="-0.0993036 -0.0467477 -0.112463">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_189" size="0.0015" group="4"/>
    </body>
    <body name="head_215" pos="-0.0374498 -0.012577 0.0305196">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_77" size="0.0015" group="4"/>
    </body>
    <body name="head_216" pos="0.00343844 0.0163753 0.0314519">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_107" size="0.0015" group="4"/>
    </body>
    <body name="head_217" pos="-0.00203488 0.034555 0.00991739">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_218" pos="-0.0477738 -0.0280105 0.0089186">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_92" size="0.0015" group="4"/>
    </body>
    <body name="head_219" pos="-0.0377507 0.0352408 0.123706">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_29" size="0.0015" group="4"/>
    </body>
    <body name="head_220" pos="-0.0745853 -0.0560655 0.145366">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_221" pos="-0.0793289 -0.0510558 -0.113061">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_190" size="0.0015" group="4"/>
    </body>
    <body name="head_222" pos="-0.0681146 -0.0485786 0.147027">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_223" pos="-0.0828402 -0.017539 0.175145">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_224" pos="-0.0823365 -0.00775355 0.180497">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_225" pos="-0.112297 -0.0492433 -0.120115">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_191" size="0.0015" group="4"/>
    </body>
    <body name="head_226" pos="-0.0760177 -0.0518416 0.14139">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_227" pos="0.0040451 0.0178921 0.015452">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_228" pos="-0.0207597 -0.0166943 0.0117949">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_100" size="0.0015" group="4"/>
    </body>
    <body name="head_229" pos="-0.0687196 -0.0473738 0.150638">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_230" pos="-0.0120219 -0.0321484 0.0133251">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_231" pos="-0.00924031 0.039553 0.102218">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_232" pos="-7.48599e-05 -0.00534915 0.0119281">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_233" pos="-0.104193 -0.0434191 -0.119971">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_192" size="0.0015" group="4"/>
    </body>
    <body name="head_234" pos="-0.079262 -0.0557077 0.147809">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_235" pos="-0.0665689 -0.0223025 -0.00384776">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_142" size="0.0015" group="4"/>
    </body>
    <body name="head_236" pos="-0.0675031 0.0362576 -0.0710598">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_147" size="0.0015" group="4"/>
    </body>
    <body name="head_237" pos="-0.0148694 0.0363336 0.119125">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_54" size="0.0015" group="4"/>
    </body>
    <body name="head_238" pos="-0.102165 0.0535358 -0.117175">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_193" size="0.0015" group="4"/>
    </body>
    <body name="head_239" pos="-0.0807191 -0.0518679 0.151838">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_240" pos="-0.0229552 0.0269478 0.00318089">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_241" pos="-0.0439485 0.0266126 -0.0780064">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_242" pos="-0.0213263 -0.0179881 0.0176673">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_99" size="0.0015" group="4"/>
    </body>
    <body name="head_243" pos="-0.0757184 0.0493885 -0.0930747">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_244" pos="-0.0172185 0.0475206 0.103339">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_59" size="0.0015" group="4"/>
    </body>
    <body name="head_245" pos="-0.023002 -0.0356412 0.0568625">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_52" size="0.0015" group="4"/>
    </body>
    <body name="head_246" pos="0.00534579 0.029141 0.0061877">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_247" pos="-0.00317374 0.0210606 0.00948098">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_248" pos="0.00711762 0.00981029 0.0256632">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_249" pos="-0.0209773 -0.0313656 0.00652694">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_250" pos="-0.00529995 0.0219099 0.117004">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_251" pos="-0.0805082 0.0486312 -0.10647">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_138" size="0.0015" group="4"/>
    </body>
    <body name="head_252" pos="-0.106809 0.0565165 -0.110593">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_194" size="0.0015" group="4"/>
    </body>
    <body name="head_253" pos="-0.0798789 -0.054615 0.145761">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_254" pos="-0.00615097 0.0177214 0.12543">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_255" pos="-0.00208896 0.0271531 0.00674745">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_256" pos="0.00564436 0.0106002 0.0222362">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_257" pos="-0.0425867 -0.0197639 0.00442472">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_95" size="0.0015" group="4"/>
    </body>
    <body name="head_258" pos="-0.0750383 0.0480109 -0.0822761">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_259" pos="-0.0744131 0.048763 -0.079981">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_260" pos="-0.0603536 0.0385687 -0.0782513">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_158" size="0.0015" group="4"/>
    </body>
    <body name="head_261" pos="-0.0752902 -0.0483931 -0.0980546">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_262" pos="-0.00467811 0.0217803 0.118844">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_263" pos="-0.00127358 0.0265957 0.00856284">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_264" pos="-0.00925894 0.0248203 0.122829">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_58" size="0.0015" group="4"/>
    </body>
    <body name="head_265" pos="0.00108595 0.0107111 0.0110954">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_266" pos="-0.0733671 -0.0586508 0.142896">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_267" pos="-0.0664623 -0.0546656 0.1439">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_268" pos="0.00258795 0.0271991 0.00754685">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_269" pos="-0.117882 -0.0399442 -0.119981">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_195" size="0.0015" group="4"/>
    </body>
    <body name="head_270" pos="-0.0973211 -0.0319609 -0.119953">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_140" size="0.0015" group="4"/>
    </body>
    <body name="head_271" pos="-0.114699 -0.0507129 -0.115762">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_196" size="0.0015" group="4"/>
    </body>
    <body name="head_272" pos="-0.103229 -0.0530634 -0.118997">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_197" size="0.0015" group="4"/>
    </body>
    <body name="head_273" pos="-0.0647948 -0.0441342 0.148695">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_274" pos="-0.0170237 0.0386456 0.0987282">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_60" size="0.0015" group="4"/>
    </body>
    <body name="head_275" pos="-0.04138 -0.0187692 0.01126">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_93" size="0.0015" group="4"/>
    </body>
    <body name="head_276" pos="-0.109172 -0.0518302 -0.115857">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_198" size="0.0015" group="4"/>
    </body>
    <body name="head_277" pos="-0.0252196 -0.0541797 0.0594032">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_66" size="0.0015" group="4"/>
    </body>
    <body name="head_278" pos="-0.011976 0.0296527 0.112963">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_56" size="0.0015" group="4"/>
    </body>
    <body name="head_279" pos="-0.0783959 -0.0471616 0.151986">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_280" pos="-0.088378 -0.0533903 -0.119161">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_199" size="0.0015" group="4"/>
    </body>
    <body name="head_281" pos="-0.125031 -0.0485527 -0.120015">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_200" size="0.0015" group="4"/>
    </body>
    <body name="head_282" pos="-0.055615 -0.0187509 0.0112688">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_90" size="0.0015" group="4"/>
    </body>
    <body name="head_283" pos="-0.0843639 -0.0525293 -0.119228">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_201" size="0.0015" group="4"/>
    </body>
    <body name="head_284" pos="-0.0833173 -0.0470198 -0.115356">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_202" size="0.0015" group="4"/>
    </body>
    <body name="head_285" pos="-0.0996331 -0.0518445 -0.120004">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_203" size="0.0015" group="4"/>
    </body>
    <body name="head_286" pos="-0.0374436 -0.0608202 0.071311">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_48" size="0.0015" group="4"/>
    </body>
    <body name="head_287" pos="-0.0779857 -0.0536194 0.147589">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_288" pos="-0.0732627 -0.0558419 0.144241">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_289" pos="-0.00644022 0.0264567 0.112664">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_63" size="0.0015" group="4"/>
    </body>
    <body name="head_290" pos="-0.0811256 -0.00893867 0.178715">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_291" pos="-0.0865765 -0.0522109 -0.119983">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_204" size="0.0015" group="4"/>
    </body>
    <body name="head_292" pos="-0.0374352 -0.0154884 0.0118663">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_94" size="0.0015" group="4"/>
    </body>
    <body name="head_293" pos="-0.0754768 -0.0582758 0.143652">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_294" pos="-0.0129547 -0.0460172 0.0826645">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_47" size="0.0015" group="4"/>
    </body>
    <body name="head_295" pos="-0.0171231 -0.0220715 0.00615124">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_296" pos="-0.0073076 -0.0420345 0.0486333">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_71" size="0.0015" group="4"/>
    </body>
    <body name="head_297" pos="-0.00907325 0.0373959 0.101634">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_298" pos="-0.00550747 0.0262622 0.115423">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_299" pos="-0.114372 -0.0507996 -0.11954">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_205" size="0.0015" group="4"/>
    </body>
    <body name="head_300" pos="0.00432722 0.027131 0.00840313">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_301" pos="-0.00376557 0.0158616 0.123647">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_80" size="0.0015" group="4"/>
    </body>
    <body name="head_302" pos="-0.119678 -0.0484117 -0.12017">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_206" size="0.0015" group="4"/>
    </body>
    <body name="head_303" pos="-0.0778244 -0.0568259 0.145455">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_304" pos="-0.0111819 0.0265285 0.00870341">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_102" size="0.0015" group="4"/>
    </body>
    <body name="head_305" pos="-0.11967 -0.0497225 -0.119755">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_207" size="0.0015" group="4"/>
    </body>
    <body name="head_306" pos="-0.0727564 0.0589267 -0.0137534">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_149" size="0.0015" group="4"/>
    </body>
    <body name="head_307" pos="-0.103209 -0.0200809 0.168995">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_308" pos="0.0083232 -0.0076035 0.0575814">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_75" size="0.0015" group="4"/>
    </body>
    <body name="head_309" pos="-0.0724421 -0.0476458 -0.0773596">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_310" pos="-0.106769 -0.0526021 -0.110692">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_208" size="0.0015" group="4"/>
    </body>
    <body name="head_311" pos="-0.0265109 0.0209055 -0.0111974">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_152" size="0.0015" group="4"/>
    </body>
    <body name="head_312" pos="-0.0667906 0.000576705 -0.00597988">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_141" size="0.0015" group="4"/>
    </body>
    <body name="head_313" pos="-0.179681 -0.0138847 0.0330636">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_2" size="0.0015" group="4"/>
    </body>
    <body name="head_314" pos="-0.16879 0.00580225 0.0186312">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_0" size="0.0015" group="4"/>
    </body>
    <body name="head_315" pos="-0.0936471 -0.000754721 -0.00594551">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_112" size="0.0015" group="4"/>
    </body>
    <body name="head_316" pos="-0.0435704 0.0121473 0.0112574">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_36" size="0.0015" group="4"/>
    </body>
    <body name="head_317" pos="-0.127452 -0.0496463 -0.0880022">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_318" pos="-0.00496845 -0.0326185 0.0847999">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_49" size="0.0015" group="4"/>
    </body>
    <body name="head_319" pos="-0.0119774 -0.043686 0.0845258">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_46" size="0.0015" group="4"/>
    </body>
    <body name="head_320" pos="-0.0028776 -0.0345325 0.0351109">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_74" size="0.0015" group="4"/>
    </body>
    <body name="head_321" pos="-0.00648358 -0.0383301 0.0530664">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_70" size="0.0015" group="4"/>
    </body>
    <body name="head_322" pos="0.00686713 -0.0172057 0.0539998">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_73" size="0.0015" group="4"/>
    </body>
    <body name="head_323" pos="-0.145893 -0.0154409 -0.0981683">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_324" pos="-0.141834 -0.0354743 -0.0976108">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_325" pos="-0.0506607 -0.0251883 0.155846">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_326" pos="-0.0540561 0.0266162 -0.100231">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_327" pos="-0.15097 0.0168362 -0.0272456">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_113" size="0.0015" group="4"/>
    </body>
    <body name="head_328" pos="-0.140234 0.0528939 0.0947355">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_329" pos="-0.0667437 0.0140532 -0.120042">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_139" size="0.0015" group="4"/>
    </body>
    <body name="head_330" pos="-0.106526 -0.0509489 -0.120008">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_209" size="0.0015" group="4"/>
    </body>
    <body name="head_331" pos="-0.0947723 0.00247539 0.00411181">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_125" size="0.0015" group="4"/>
    </body>
    <body name="head_332" pos="-0.0553857 0.0614212 0.104387">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_28" size="0.0015" group="4"/>
    </body>
    <body name="head_333" pos="-0.0646448 0.0165985 0.168791">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_27" size="0.0015" group="4"/>
    </body>
    <body name="head_334" pos="-0.0660778 0.040057 0.156074">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
      <site name="skin_24" size="0.0015" group="4"/>
    </body>
    <body name="head_335" pos="-0.118809 -0.0511566 -0.0966141">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="head_336" pos="-0.0518504 0.0326125 -0.0769681">
      <inertial pos="0 0 0" mass="0.0148368" diaginertia="2.4728e-07 2.4728e-07 2.4728e-07"/>
      <joint type="slide" axis="1 0 0"/>
      <joint type="slide" axis="0 1 0"/>
      <joint type="slide"/>
    </body>
    <body name="skull">
      <geom name="cranium" size="0.0550307 0.0300521" pos="-0.0901562 0 0.0899975" quat="0.707107 0 -0.707107 0" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
      <geom name="maxilla" size="0.0300521 0.0279991 0.00999973" pos="-0.0450781 0 0.0299992" type="box" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
      <geom name="spine" size="0.0200112 0.0449988" pos="-0.100174 0 -0.0649982" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
      <site name="anchor_0" size="0.0015" pos="-0.16879 0.00580225 0.0186312" group="4"/>
      <site name="anchor_1" size="0.0015" pos="-0.115977 0.00472308 0.0254807" group="4"/>
      <site name="anchor_2" size="0.0015" pos="-0.179681 -0.0138846 0.0330636" group="4"/>
      <site name="anchor_3" size="0.0015" pos="-0.166105 -0.0267744 0.0137609" group="4"/>
      <site name="anchor_4" size="0.0015" pos="-0.115772 -0.00324183 0.147055" group="4"/>
      <site name="anchor_5" size="0.0015" pos="-0.150482 -0.0610003 0.0699718" group="4"/>
      <site name="anchor_6" size="0.0015" pos="-0.151581 0.00323534 0.163572" group="4"/>
      <site name="anchor_7" size="0.0015" pos="-0.139144 -0.0510713 0.14397" group="4"/>
      <site name="anchor_8" size="0.0015" pos="-0.0948557 -0.0578566 0.143097" group="4"/>
      <site name="anchor_9" size="0.0015" pos="-0.0967037 -0.00630022 0.0842521" group="4"/>
      <site name="anchor_10" size="0.0015" pos="-0.0912959 0.0277908 0.122824" group="4"/>
      <site name="anchor_11" size="0.0015" pos="-0.191221 -0.0115632 0.0633024" group="4"/>
      <site name="anchor_12" size="0.0015" pos="-0.0754788 -0.0444675 0.138937" group="4"/>
      <site name="anchor_13" size="0.0015" pos="-0.0716905 -0.0385334 0.0148585" group="4"/>
      <site name="anchor_14" size="0.0015" pos="-0.134528 -0.0574446 0.0111226" group="4"/>
      <site name="anchor_15" size="0.0015" pos="-0.100076 -0.0766498 0.0904307" group="4"/>
      <site name="anchor_16" size="0.0015" pos="-0.0569921 0.0208319 0.0659368" group="4"/>
      <site name="anchor_17" size="0.0015" pos="-0.060644 -0.000800387 0.0429333" group="4"/>
      <site name="anchor_18" size="0.0015" pos="-0.0939296 0.0723099 0.116404" group="4"/>
      <site name="anchor_19" size="0.0015" pos="-0.045353 -0.0226955 0.0911645" group="4"/>
      <site name="anchor_20" size="0.0015" pos="-0.060875 -0.0285235 0.0254018" group="4"/>
      <site name="anchor_21" size="0.0015" pos="-0.0614787 -0.0716467 0.0878489" group="4"/>
      <site name="anchor_22" size="0.0015" pos="-0.0630398 0.0574598 0.128071" group="4"/>
      <site name="anchor_23" size="0.0015" pos="-0.07174 -0.01674 0.0118463" group="4"/>
      <site name="anchor_24" size="0.0015" pos="-0.0660778 0.040057 0.156074" group="4"/>
      <site name="anchor_25" size="0.0015" pos="-0.057252 0.053179 0.140352" group="4"/>
      <site name="anchor_26" size="0.0015" pos="-0.0979792 0.0395712 0.170321" group="4"/>
      <site name="anchor_27" size="0.0015" pos="-0.0646448 0.0165985 0.168791" group="4"/>
      <site name="anchor_28" size="0.0015" pos="-0.0553857 0.0614212 0.104387" group="4"/>
      <site name="anchor_29" size="0.0015" pos="-0.0377507 0.0352408 0.123706" group="4"/>
      <site name="anchor_30" size="0.0015" pos="-0.0500584 -0.0112258 0.0246925" group="4"/>
      <site name="anchor_31" size="0.0015" pos="-0.0708508 0.020753 0.0317984" group="4"/>
      <site name="anchor_32" size="0.0015" pos="-0.0477613 0.0670885 0.0458123" group="4"/>
      <site name="anchor_33" size="0.0015" pos="-0.0188517 0.0209094 0.0550849" group="4"/>
      <site name="anchor_34" size="0.0015" pos="-0.0680035 0.0177595 0.010767" group="4"/>
      <site name="anchor_35" size="0.0015" pos="-0.0720176 0.024165 0.00988127" group="4"/>
      <site name="anchor_36" size="0.0015" pos="-0.0435704 0.0121473 0.0112574" group="4"/>
      <site name="anchor_37" size="0.0015" pos="-0.0514646 0.067961 0.091609" group="4"/>
      <site name="anchor_38" size="0.0015" pos="-0.0058921 0.0412282 0.0685857" group="4"/>
      <site name="anchor_39" size="0.0015" pos="-0.0188768 -0.037935 0.125999" group="4"/>
      <site name="anchor_40" size="0.0015" pos="-0.0271479 0.0442549 0.127545" group="4"/>
      <site name="anchor_41" size="0.0015" pos="-0.0247422 0.0416584 0.129385" group="4"/>
      <site name="anchor_42" size="0.0015" pos="-0.03215 0.0426097 0.139738" group="4"/>
      <site name="anchor_43" size="0.0015" pos="-0.022553 -0.0368914 0.0757421" group="4"/>
      <site name="anchor_44" size="0.0015" pos="-0.0234292 -0.0527838 0.0799832" group="4"/>
      <site name="anchor_45" size="0.0015" pos="-0.0154613 -0.047785 0.0977698" group="4"/>
      <site name="anchor_46" size="0.0015" pos="-0.0119774 -0.043686 0.0845258" group="4"/>
      <site name="anchor_47" size="0.0015" pos="-0.0129547 -0.0460172 0.0826645" group="4"/>
      <site name="anchor_48" size="0.0015" pos="-0.0374436 -0.0608202 0.071311" group="4"/>
      <site name="anchor_49" size="0.0015" pos="-0.00496845 -0.0326185 0.0847999" group="4"/>
      <site name="anchor_50" size="0.0015" pos="-0.0429346 -0.0624248 0.110938" group="4"/>
      <site name="anchor_51" size="0.0015" pos="-0.0092305 -0.041008 0.0687961" group="4"/>
      <site name="anchor_52" size="0.0015" pos="-0.023002 -0.0356413 0.0568625" group="4"/>
      <site name="anchor_53" size="0.0015" pos="-0.0101312 -0.0440258 0.0656489" group="4"/>
      <site name="anchor_54" size="0.0015" pos="-0.0148694 0.0363336 0.119125" group="4"/>
      <site name="anchor_55" size="0.0015" pos="-0.0143699 0.0280189 0.127479" group="4"/>
      <site name="anchor_56" size="0.0015" pos="-0.011976 0.0296527 0.112963" group="4"/>
      <site name="anchor_57" size="0.0015" pos="-0.0139527 0.0175555 0.117688" group="4"/>
      <site name="anchor_58" size="0.0015" pos="-0.00925894 0.0248203 0.122829" group="4"/>
      <site name="anchor_59" size="0.0015" pos="-0.0172185 0.0475206 0.103339" group="4"/>
      <site name="anchor_60" size="0.0015" pos="-0.0170237 0.0386456 0.0987282" group="4"/>
      <site name="anchor_61" size="0.0015" pos="-0.00633682 0.0307441 0.112003" group="4"/>
      <site name="anchor_62" size="0.0015" pos="-0.0075805 0.0310034 0.108324" group="4"/>
      <site name="anchor_63" size="0.0015" pos="-0.00644022 0.0264567 0.112664" group="4"/>
      <site name="anchor_64" size="0.0015" pos="-0.000932694 -0.0262481 0.104745" group="4"/>
      <site name="anchor_65" size="0.0015" pos="-0.0314389 -0.0403611 0.137146" group="4"/>
      <site name="anchor_66" size="0.0015" pos="-0.0252196 -0.0541797 0.0594032" group="4"/>
      <site name="anchor_67" size="0.0015" pos="-0.00895784 -0.018943 0.131068" group="4"/>
      <site name="anchor_68" size="0.0015" pos="-0.0431768 -0.0412851 0.147186" group="4"/>
      <site name="anchor_69" size="0.0015" pos="0.00834055 -0.012434 0.0773907" group="4"/>
      <site name="anchor_70" size="0.0015" pos="-0.00648358 -0.0383301 0.0530664" group="4"/>
      <site name="anchor_71" size="0.0015" pos="-0.0073076 -0.0420344 0.0486333" group="4"/>
      <site name="anchor_72" size="0.0015" pos="-0.0215336 -0.0356655 0.039411" group="4"/>
      <site name="anchor_73" size="0.0015" pos="0.00686713 -0.0172057 0.0539998" group="4"/>
      <site name="anchor_74" size="0.0015" pos="-0.0028776 -0.0345325 0.0351109" group="4"/>
      <site name="anchor_75" size="0.0015" pos="0.0083232 -0.0076035 0.0575814" group="4"/>
      <site name="anchor_76" size="0.0015" pos="0.00783368 0.00564469 0.0843663" group="4"/>
      <site name="anchor_77" size="0.0015" pos="-0.0374499 -0.012577 0.0305196" group="4"/>
      <site name="anchor_78" size="0.0015" pos="-0.0372363 -0.0621363 0.0285086" group="4"/>
      <site name="anchor_79" size="0.0015" pos="-0.0586706 -0.068438 0.0414943" group="4"/>
      <site name="anchor_80" size="0.0015" pos="-0.00376557 0.0158616 0.123647" group="4"/>
      <site name="anchor_81" size="0.0015" pos="-0.00301939 0.0128164 0.125684" group="4"/>
      <site name="anchor_82" size="0.0015" pos="-0.0924367 0.0233718 0.0102766" group="4"/>
      <site name="anchor_83" size="0.0015" pos="-0.0696529 -0.00457575 0.0115219" group="4"/>
      <site name="anchor_84" size="0.0015" pos="-0.08874 -0.00074 0.0112741" group="4"/>
      <site name="anchor_85" size="0.0015" pos="-0.0512688 0.0266692 -0.00165862" group="4"/>
      <site name="anchor_86" size="0.0015" pos="-0.0561038 -0.015767 0.0118277" group="4"/>
      <site name="anchor_87" size="0.0015" pos="-0.06299 -0.01874 0.0112741" group="4"/>
      <site name="anchor_88" size="0.0015" pos="-0.0604924 0.0238395 -0.00951349" group="4"/>
      <site name="anchor_89" size="0.0015" pos="-0.0319907 0.0257201 0.0091063" group="4"/>
      <site name="anchor_90" size="0.0015" pos="-0.055615 -0.0187509 0.0112688" group="4"/>
      <site name="anchor_91" size="0.0015" pos="-0.066115 -0.0217896 0.00916349" group="4"/>
      <site name="anchor_92" size="0.0015" pos="-0.0477738 -0.0280105 0.0089186" group="4"/>
      <site name="anchor_93" size="0.0015" pos="-0.04138 -0.0187692 0.01126" group="4"/>
      <site name="anchor_94" size="0.0015" pos="-0.0374352 -0.0154884 0.0118663" group="4"/>
      <site name="anchor_95" size="0.0015" pos="-0.0425867 -0.0197639 0.00442472" group="4"/>
      <site name="anchor_96" size="0.0015" pos="-0.03274 -0.0187692 0.01126" group="4"/>
      <site name="anchor_97" size="0.0015" pos="-0.0514037 -0.0209708 -0.00376983" group="4"/>
      <site name="anchor_98" size="0.0015" pos="-0.0357752 -0.0223302 0.000183363" group="4"/>
      <site name="anchor_99" size="0.0015" pos="-0.0213262 -0.0179881 0.0176673" group="4"/>
      <site name="anchor_100" size="0.0015" pos="-0.0207597 -0.0166943 0.0117949" group="4"/>
      <site name="anchor_101" size="0.0015" pos="-0.0268937 0.00883407 0.0115715" group="4"/>
      <site name="anchor_102" size="0.0015" pos="-0.0111819 0.0265285 0.00870341" group="4"/>
      <site name="anchor_103" size="0.0015" pos="-0.0117555 0.00350541 0.0336385" group="4"/>
      <site name="anchor_104" size="0.0015" pos="-0.00862872 -0.00415614 0.0120477" group="4"/>
      <site name="anchor_105" size="0.0015" pos="-0.0102419 -0.0175608 0.0115682" group="4"/>
      <site name="anchor_106" size="0.0015" pos="0.00497028 0.0217265 0.049511" group="4"/>
      <site name="anchor_107" size="0.0015" pos="0.00343844 0.0163753 0.0314519" group="4"/>
      <site name="anchor_108" size="0.0015" pos="0.000178397 0.0311094 0.0181871" group="4"/>
      <site name="anchor_109" size="0.0015" pos="-0.107742 0.00101205 -0.0456604" group="4"/>
      <site name="anchor_110" size="0.0015" pos="-0.153581 0.0132159 -0.0540403" group="4"/>
      <site name="anchor_111" size="0.0015" pos="-0.150725 0.02126 -0.05274" group="4"/>
      <site name="anchor_112" size="0.0015" pos="-0.0936471 -0.000754721 -0.00594551" group="4"/>
      <site name="anchor_113" size="0.0015" pos="-0.15097 0.0168362 -0.0272456" group="4"/>
      <site name="anchor_114" size="0.0015" pos="-0.157629 0.00164583 -0.0340567" group="4"/>
      <site name="anchor_115" size="0.0015" pos="-0.14585 0.0312042 -0.0323134" group="4"/>
      <site name="anchor_116" size="0.0015" pos="-0.153764 -0.00202921 -0.0693805" group="4"/>
      <site name="anchor_117" size="0.0015" pos="-0.150725 0.02126 -0.06674" group="4"/>
      <site name="anchor_118" size="0.0015" pos="-0.137485 0.0417933 -0.0532745" group="4"/>
      <site name="anchor_119" size="0.0015" pos="-0.153686 0.011635 -0.07299" group="4"/>
      <site name="anchor_120" size="0.0015" pos="-0.147379 -0.0303466 -0.0288715" group="4"/>
      <site name="anchor_121" size="0.0015" pos="-0.0802949 -0.0311398 -0.0663398" group="4"/>
      <site name="anchor_122" size="0.0015" pos="-0.0889685 0.0262982 -0.00810244" group="4"/>
      <site name="anchor_123" size="0.0015" pos="-0.153891 -0.0206625 -0.0688635" group="4"/>
      <site name="anchor_124" size="0.0015" pos="-0.0978487 -0.0250494 -0.00400849" group="4"/>
      <site name="anchor_125" size="0.0015" pos="-0.0947723 0.00247539 0.00411181" group="4"/>
      <site name="anchor_126" size="0.0015" pos="-0.152697 0.0154479 -0.0795594" group="4"/>
      <site name="anchor_127" size="0.0015" pos="-0.0812265 0.0361644 -0.072229" group="4"/>
      <site name="anchor_128" size="0.0015" pos="-0.126732 0.0466499 -0.075792" group="4"/>
      <site name="anchor_129" size="0.0015" pos="-0.0996328 0.0160997 -0.0986628" group="4"/>
      <site name="anchor_130" size="0.0015" pos="-0.134194 -0.000816228 -0.0966521" group="4"/>
      <site name="anchor_131" size="0.0015" pos="-0.126317 -0.00918941 -0.119996" group="4"/>
      <site name="anchor_132" size="0.0015" pos="-0.0628335 0.0150153 -0.0755769" group="4"/>
      <site name="anchor_133" size="0.0015" pos="-0.0911927 0.0357816 -0.119969" group="4"/>
      <site name="anchor_134" size="0.0015" pos="-0.0771215 0.0282928 -0.108848" group="4"/>
      <site name="anchor_135" size="0.0015" pos="-0.103473 0.0440887 -0.119947" group="4"/>
      <site name="anchor_136" size="0.0015" pos="-0.0894793 0.0495552 -0.114363" group="4"/>
      <site name="anchor_137" size="0.0015" pos="-0.0918003 0.0513882 -0.111863" group="4"/>
      <site name="anchor_138" size="0.0015" pos="-0.0805082 0.0486312 -0.10647" group="4"/>
      <site name="anchor_139" size="0.0015" pos="-0.0667437 0.0140532 -0.120042" group="4"/>
      <site name="anchor_140" size="0.0015" pos="-0.0973211 -0.0319609 -0.119953" group="4"/>
      <site name="anchor_141" size="0.0015" pos="-0.0667906 0.000576705 -0.00597988" group="4"/>
      <site name="anchor_142" size="0.0015" pos="-0.0665689 -0.0223025 -0.00384776" group="4"/>
      <site name="anchor_143" size="0.0015" pos="-0.118078 -0.054446 -0.0260095" group="4"/>
      <site name="anchor_144" size="0.0015" pos="-0.134628 -0.0451528 -0.0241041" group="4"/>
      <site name="anchor_145" size="0.0015" pos="-0.0276954 -0.00454256 -0.010423" group="4"/>
      <site name="anchor_146" size="0.0015" pos="-0.0710623 0.0505168 -0.0517915" group="4"/>
      <site name="anchor_147" size="0.0015" pos="-0.0675031 0.0362576 -0.0710598" group="4"/>
      <site name="anchor_173" size="0.0015" pos="-0.15515 0.00723808 -0.119939" group="4"/>
      <site name="anchor_174" size="0.0015" pos="-0.149841 -0.0274636 -0.11998" group="4"/>
      <site name="anchor_175" size="0.0015" pos="-0.148463 0.0262512 -0.119864" group="4"/>
      <site name="anchor_176" size="0.0015" pos="-0.132331 -0.0471482 -0.120268" group="4"/>
      <site name="anchor_177" size="0.0015" pos="-0.11485 0.0575164 -0.119987" group="4"/>
      <site name="anchor_178" size="0.0015" pos="-0.0948413 -0.0547708 -0.118749" group="4"/>
      <site name="anchor_179" size="0.0015" pos="-0.09274 -0.05274 -0.12" group="4"/>
      <site name="anchor_180" size="0.0015" pos="-0.080413 -0.0516819 -0.119966" group="4"/>
      <site name="anchor_181" size="0.0015" pos="-0.0744188 0.0496186 -0.11998" group="4"/>
      <site name="anchor_182" size="0.0015" pos="-0.0534534 0.029862 -0.119947" group="4"/>
      <site name="anchor_183" size="0.0015" pos="-0.0511585 0.0267971 -0.120069" group="4"/>
      <site name="anchor_184" size="0.0015" pos="-0.0475126 -0.024128 -0.119913" group="4"/>
      <site name="anchor_185" size="0.0015" pos="-0.119984 -0.0463474 -0.116854" group="4"/>
      <site name="anchor_186" size="0.0015" pos="-0.125626 -0.0488138 -0.11633" group="4"/>
      <site name="anchor_187" size="0.0015" pos="-0.0962804 0.053889 -0.119984" group="4"/>
      <site name="anchor_188" size="0.0015" pos="-0.0831179 -0.052334 -0.112957" group="4"/>
      <site name="anchor_189" size="0.0015" pos="-0.0993036 -0.0467477 -0.112463" group="4"/>
      <site name="anchor_190" size="0.0015" pos="-0.0793289 -0.0510559 -0.113061" group="4"/>
      <site name="anchor_191" size="0.0015" pos="-0.112297 -0.0492433 -0.120115" group="4"/>
      <site name="anchor_192" size="0.0015" pos="-0.104193 -0.0434191 -0.119971" group="4"/>
      <site name="anchor_193" size="0.0015" pos="-0.102165 0.0535358 -0.117175" group="4"/>
      <site name="anchor_194" size="0.0015" pos="-0.106809 0.0565165 -0.110593" group="4"/>
      <site name="anchor_195" size="0.0015" pos="-0.117882 -0.0399442 -0.119981" group="4"/>
      <site name="anchor_196" size="0.0015" pos="-0.114699 -0.0507129 -0.115762" group="4"/>
      <site name="anchor_197" size="0.0015" pos="-0.103229 -0.0530634 -0.118997" group="4"/>
      <site name="anchor_198" size="0.0015" pos="-0.109172 -0.0518302 -0.115857" group="4"/>
      <site name="anchor_199" size="0.0015" pos="-0.088378 -0.0533903 -0.119161" group="4"/>
      <site name="anchor_200" size="0.0015" pos="-0.125031 -0.0485528 -0.120015" group="4"/>
      <site name="anchor_201" size="0.0015" pos="-0.0843639 -0.0525293 -0.119228" group="4"/>
      <site name="anchor_202" size="0.0015" pos="-0.0833173 -0.0470198 -0.115356" group="4"/>
      <site name="anchor_203" size="0.0015" pos="-0.0996331 -0.0518445 -0.120004" group="4"/>
      <site name="anchor_204" size="0.0015" pos="-0.0865765 -0.0522109 -0.119983" group="4"/>
      <site name="anchor_205" size="0.0015" pos="-0.114372 -0.0507996 -0.11954" group="4"/>
      <site name="anchor_206" size="0.0015" pos="-0.119678 -0.0484117 -0.12017" group="4"/>
      <site name="anchor_207" size="0.0015" pos="-0.11967 -0.0497225 -0.119755" group="4"/>
      <site name="anchor_208" size="0.0015" pos="-0.106769 -0.0526021 -0.110692" group="4"/>
      <site name="anchor_209" size="0.0015" pos="-0.106526 -0.0509489 -0.120008" group="4"/>
      <body name="mandible" pos="-0.0851475 0 0.0119997">
        <joint name="jaw" range="0 0.523599" ref="0.261799" armature="0.005" damping="0.5" axis="0 1 0" limited="true"/>
        <geom name="ramus_l" size="0.00700391 0.0206716" pos="0.00500868 0.0464985 -0.0269993" quat="0.991838 -0.0365791 -0.122146 0" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
        <geom name="ramus_r" size="0.00700391 0.0206716" pos="0.00500868 -0.0464985 -0.0269993" quat="0.991838 0.0365791 -0.122146 0" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
        <geom name="body_l" size="0.00700391 0.0299561" pos="0.0375651 0.0334989 -0.0494986" quat="0.736021 -0.260783 -0.624713 0" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
        <geom name="body_r" size="0.00700391 0.0299561" pos="0.0375651 -0.0334989 -0.0494986" quat="0.736021 0.260783 -0.624713 0" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
        <geom name="chin" size="0.00800447 0.0219993" pos="0.0671163 0 -0.0539985" quat="0.707107 0.707107 0 0" type="capsule" contype="2" conaffinity="2" rgba="0.93 0.91 0.84 1" mass="0.0001"/>
        <site name="anchor_148" size="0.0015" pos="0.00705212 0.0659969 0.0047616" group="4"/>
        <site name="anchor_149" size="0.0015" pos="0.0123912 0.0589267 -0.025753" group="4"/>
        <site name="anchor_150" size="0.0015" pos="-0.0350522 0.0565755 -0.0247989" group="4"/>
        <site name="anchor_151" size="0.0015" pos="0.0503485 0.0589407 -0.0171891" group="4"/>
        <site name="anchor_152" size="0.0015" pos="0.0586366 0.0209055 -0.023197" group="4"/>
        <site name="anchor_153" size="0.0015" pos="0.0207588 0.0466602 -0.0844665" group="4"/>
        <site name="anchor_154" size="0.0015" pos="0.0457858 -0.0574318 -0.0344948" group="4"/>
        <site name="anchor_155" size="0.0015" pos="0.0075348 -0.0514611 -0.0657678" group="4"/>
        <site name="anchor_156" size="0.0015" pos="-0.00959247 -0.0547479 -0.0797397" group="4"/>
        <site name="anchor_157" size="0.0015" pos="0.0405505 0.0391882 -0.0746598" group="4"/>
        <site name="anchor_158" size="0.0015" pos="0.024794 0.0385687 -0.090251" group="4"/>
        <site name="anchor_159" size="0.0015" pos="0.0178793 0.0430648 -0.0916884" group="4"/>
        <site name="anchor_160" size="0.0015" pos="0.0815134 0.0182055 -0.0379993" group="4"/>
        <site name="anchor_161" size="0.0015" pos="0.0734255 0.0164863 -0.068342" group="4"/>
        <site name="anchor_162" size="0.0015" pos="-0.00759247 -0.0545187 -0.0837397" group="4"/>
        <site name="anchor_163" size="0.0015" pos="0.0724738 -0.0369975 -0.0489876" group="4"/>
        <site name="anchor_164" size="0.0015" pos="0.0843567 -0.00502421 -0.0534022" group="4"/>
        <site name="anchor_165" size="0.0015" pos="0.0763648 -0.00347091 -0.066086" group="4"/>
        <site name="anchor_166" size="0.0015" pos="0.0605983 -0.015168 -0.0802246" group="4"/>
        <site name="anchor_167" size="0.0015" pos="0.0640722 0.0471989 -0.0434027" group="4"/>
        <site name="anchor_168" size="0.0015" pos="0.092437 0.0179871 -0.0248719" group="4"/>
        <site name="anchor_169" size="0.0015" pos="0.0490802 0.0214867 -0.0865229" group="4"/>
        <site name="anchor_170" size="0.0015" pos="0.078673 0.0414341 -0.0222186" group="4"/>
        <site name="anchor_171" size="0.0015" pos="0.0924247 0.0226161 -0.0142627" group="4"/>
        <site name="anchor_172" size="0.0015" pos="0.071544 -0.0217308 -0.0210242" group="4"/>
      </body>
    </body>
  </worldbody>

  <deformable>
    <flex name="head" dim="3" radius="0.001" rgba="0.92 0.74 0.64 0.55" body="head_0 head_1 head_2 head_3 head_4 head_5 head_6 head_7 head_8 head_9 head_10 head_11 head_12 head_13 head_14 head_15 head_16 head_17 head_18 head_19 head_20 head_21 head_22 head_23 head_24 head_25 head_26 head_27 head_28 head_29 head_30 head_31 head_32 head_33 head_34 head_35 head_36 head_37 head_38 head_39 head_40 head_41 head_42 head_43 head_44 head_45 head_46 head_47 head_48 head_49 head_50 head_51 head_52 head_53 head_54 head_55 head_56 head_57 head_58 head_59 head_60 head_61 head_62 head_63 head_64 head_65 head_66 head_67 head_68 head_69 head_70 head_71 head_72 head_73 head_74 head_75 head_76 head_77 head_78 head_79 head_80 head_81 head_82 head_83 head_84 head_85 head_86 head_87 head_88 head_89 head_90 head_91 head_92 head_93 head_94 head_95 head_96 head_97 head_98 head_99 head_100 head_101 head_102 head_103 head_104 head_105 head_106 head_107 head_108 head_109 head_110 head_111 head_112 head_113 head_114 head_115 head_116 head_117 head_118 head_119 head_120 head_121 head_122 head_123 head_124 head_125 head_126 head_127 head_128 head_129 head_130 head_131 head_132 head_133 head_134 head_135 head_136 head_137 head_138 head_139 head_140 head_141 head_142 head_143 head_144 head_145 head_146 head_147 head_148 head_149 head_150 head_151 head_152 head_153 head_154 head_155 head_156 head_157 head_158 head_159 head_160 head_161 head_162 head_163 head_164 head_165 head_166 head_167 head_168 head_169 head_170 head_171 head_172 head_173 head_174 head_175 head_176 head_177 head_178 head_179 head_180 head_181 head_182 head_183 head_184 head_185 head_186 head_187 head_188 head_189 head_190 head_191 head_192 head_193 head_194 head_195 head_196 head_197 head_198 head_199 head_200 head_201 head_202 head_203 head_204 head_205 head_206 head_207 head_208 head_209 head_210 head_211 head_212 head_213 head_214 head_215 head_216 head_217 head_218 head_219 head_220 head_221 head_222 head_223 head_224 head_225 head_226 head_227 head_228 head_229 head_230 head_231 head_232 head_233 head_234 head_235 head_236 head_237 head_238 head_239 head_240 head_241 head_242 head_243 head_244 head_245 head_246 head_247 head_248 head_249 head_250 head_251 head_252 head_253 head_254 head_255 head_256 head_257 head_258 head_259 head_260 head_261 head_262 head_263 head_264 head_265 head_266 head_267 head_268 head_269 head_270 head_271 head_272 head_273 head_274 head_275 head_276 head_277 head_278 head_279 head_280 head_281 head_282 head_283 head_284 head_285 head_286 head_287 head_288 head_289 head_290 head_291 head_292 head_293 head_294 head_295 head_296 head_297 head_298 head_299 head_300 head_301 head_302 head_303 head_304 head_305 head_306 head_307 head_308 head_309 head_310 head_311 head_312 head_313 head_314 head_315 head_316 head_317 head_318 head_319 head_320 head_321 head_322 head_323 head_324 head_325 head_326 head_327 head_328 head_329 head_330 head_331 head_332 head_333 head_334 head_335 head_336" element="211 84 90 105 180 185 54 251 60 33 35 161 165 178 189 71 113 123 151 162 156 103 79 88 306 59 91 167 244 237 274 219 52 174 43 197 197 261 284 58 57 284 197 67 186 135 232 228 59 49 38 194 278 231 274 139 201 167 91 154 126 163 153 180 187 262 264 250 271 214 233 276 18 166 39 26 0 1 178 18 1 166 18 26 5 3 314 184 165 18 29 0 166 169 179 178 60 75 88 161 145 195 143 162 162 245 143 145 29 72 147 88 53 26 129 307 133 69 62 131 46 127 332 179 179 195 332 46 73 179 127 46 18 178 165 39 178 162 145 189 162 113 100 107 130 122 176 311 1 178 18 166 38 165 194 49 161 132 50 64 178 194 165 145 122 255 311 109 178 164 71 39 138 180 54 31 314 3 165 184 165 3 314 313 143 195 134 162 90 87 211 75 255 122 128 109 41 63 165 51 147 63 165 41 64 132 91 98 93 162 100 107 93 162 107 140 26 307 37 166 23 34 21 180 7 19 323 6 37 166 12 26 7 6 323 153 21 180 153 23 178 169 179 162 334 219 179 162 162 179 333 169 93 162 95 100 333 146 166 157 148 189 245 89 162 145 189 245 135 204 256 304 130 176 114 105 159 133 62 131 179 13 40 166 89 147 88 218 167 59 154 194 194 59 154 143 143 59 195 194 179 195 219 332 127 219 332 179 145 191 316 181 194 145 316 181 181 194 142 316 148 143 135 125 181 63 51 145 162 178 145 195 245 125 203 143 178 162 179 195 333 93 334 162 81 333 136 193 307 166 177 37 132 306 50 64 176 50 161 132 50 138 161 64 126 180 34 199 252 180 34 31 126 323 269 19 252 180 31 54 181 194 51 142 163 323 269 126 125 143 123 203 79 68 147 235 79 312 235 161 123 134 151 162 98 91 311 132 329 180 270 126 105 98 211 84 143 111 216 118 216 111 143 115 142 51 49 194 245 145 148 143 189 145 148 245 132 306 201 50 153 180 31 23 178 38 194 195 135 120 137 232 103 176 108 114 161 103 79 176 169 129 226 164 183 304 115 217 147 189 218 89 72 189 147 89 97 176 105 108 111 143 134 123 143 118 123 111 195 134 274 104 105 97 211 161 93 162 140 219 93 219 140 96 167 59 91 154 201 167 50 306 91 59 82 143 325 169 162 333 162 93 334 219 333 179 166 169 82 195 78 104 50 32 306 59 161 98 132 64 313 3 314 5 135 125 322 148 120 137 308 135 169 129 164 178 164 178 85 169 271 233 269 225 302 269 271 150 169 212 267 85 306 167 50 59 306 167 91 201 317 35 33 138 129 169 166 178 105 176 114 108 105 311 130 176 105 311 176 161 304 115 227 216 130 122 114 176 325 86 93 162 86 85 95 162 162 95 100 85 331 165 41 184 107 113 187 162 162 169 86 85 35 163 138 317 126 180 199 131 180 141 199 131 316 154 194 167 127 94 332 219 184 331 315 41 336 211 90 241 105 90 211 97 274 195 104 332 78 332 104 195 41 147 68 235 193 333 56 157 85 178 71 162 162 71 189 178 75 211 97 161 162 134 187 195 165 39 71 72 178 145 165 189 165 41 29 147 31 54 138 32 87 80 329 83 75 90 97 211 143 194 195 145 336 211 84 90 143 204 316 145 145 143 204 215 135 215 204 143 292 204 135 215 126 180 21 34 41 161 88 235 63 165 51 145 51 145 194 181 165 145 194 51 105 161 98 311 32 64 54 138 207 106 120 230 162 85 100 101 88 161 41 60 34 180 23 31 210 5 184 22 8 138 22 210 210 138 22 184 210 8 5 22 145 191 215 204 169 178 85 162 21 153 126 6 271 150 171 152 334 93 94 219 94 334 219 73 73 219 94 127 219 93 94 96 22 29 184 41 109 311 122 130 202 333 169 325 162 203 245 286 333 202 81 325 64 306 50 32 32 138 50 64 109 311 130 105 59 50 184 49 204 265 256 304 318 123 125 113 123 113 318 162 169 129 166 307 190 169 129 279 178 129 164 39 27 32 31 138 146 333 169 202 171 317 152 30 307 169 129 190 132 306 91 201 113 100 101 162 211 196 180 329 146 166 169 333 242 135 322 148 187 162 113 151 187 107 140 112 112 107 113 187 162 187 107 140 32 138 27 24 316 194 143 145 47 175 60 161 242 215 228 135 60 161 175 309 47 161 60 44 96 219 140 182 49 38 184 59 163 138 158 153 51 331 165 41 147 72 89 88 329 180 174 270 161 174 75 329 163 174 180 270 199 180 34 252 329 211 196 326 329 326 76 80 196 329 326 76 263 304 217 115 88 41 33 60 138 41 161 33 200 227 263 115 200 217 115 263 148 277 296 170 218 89 189 148 180 329 196 131 212 164 85 169 86 169 267 85 97 176 161 105 91 183 240 154 148 89 245 277 161 88 79 103 138 180 163 161 113 162 101 318 85 286 155 162 203 162 155 286 126 153 21 180 312 235 161 315 31 180 153 138 218 275 215 191 138 153 31 16 27 17 138 16 218 148 249 89 57 284 291 270 35 138 163 161 35 163 45 161 53 307 190 144 138 41 184 315 163 174 45 161 255 240 311 109 315 138 41 161 199 133 159 131 217 255 246 109 256 216 135 304 134 274 187 195 195 219 162 179 168 156 116 119 75 174 197 329 22 29 41 28 51 165 49 194 147 165 189 72 163 171 269 323 167 59 194 49 185 54 64 138 180 54 185 138 68 218 79 147 81 333 193 202 41 28 29 33 193 333 146 202 190 202 169 229 166 177 40 333 147 41 29 88 88 33 41 29 143 162 123 203 138 50 184 32 116 156 249 88 168 249 116 156 116 103 114 156 274 195 332 219 333 157 193 146 316 143 194 154 154 143 59 91 195 59 143 82 191 215 218 189 307 177 213 37 203 162 101 155 75 103 161 97 143 111 82 183 194 49 142 167 242 135 120 322 219 140 187 162 311 176 161 132 311 132 161 98 161 312 50 176 138 161 315 50 312 161 50 315 211 84 98 64 211 161 64 98 309 75 161 174 158 22 8 138 183 143 304 154 116 249 168 117 245 277 286 203 235 41 161 315 270 48 285 214 284 280 43 52 48 284 43 214 214 284 43 197 129 279 239 53 63 191 145 181 45 35 36 163 180 161 174 163 211 161 75 329 190 53 129 307 36 35 335 163 140 187 112 254 329 196 131 76 129 253 160 239 112 151 187 113 211 87 326 329 326 80 329 87 88 235 147 41 241 90 87 211 292 186 135 204 211 98 105 161 60 161 35 44 271 269 171 150 152 36 171 271 169 279 226 129 267 86 273 169 89 88 116 249 152 281 269 30 143 115 111 183 138 161 35 33 180 174 161 329 148 143 125 245 138 158 22 317 151 134 289 187 175 161 174 309 81 333 93 136 333 325 81 93 325 333 162 93 222 273 169 267 176 114 119 122 166 177 333 157 161 79 88 235 148 242 135 215 135 215 143 148 186 292 135 228 274 139 134 187 85 155 101 162 230 249 89 170 138 327 8 10 180 185 161 138 9 138 205 10 148 145 215 143 94 96 188 219 188 332 94 219 158 138 8 153 196 77 69 326 87 329 211 75 307 177 166 157 143 162 134 123 318 123 162 203 318 203 162 101 209 156 249 99 249 88 209 218 9 138 16 153 209 88 79 218 4 314 184 5 135 125 143 118 146 202 169 190 138 32 184 20 4 184 32 20 204 265 124 256 249 207 168 117 4 210 184 327 180 185 211 161 162 219 195 187 240 183 304 154 116 168 119 117 240 201 311 91 255 109 128 246 165 184 3 29 185 138 64 161 185 211 161 64 85 162 71 286 150 269 171 152 144 213 307 146 180 161 211 329 144 146 223 213 131 69 62 76 187 162 151 134 279 190 169 229 109 240 311 91 145 191 63 189 181 191 316 292 126 329 180 131 192 206 245 321 211 64 185 236 318 203 101 319 203 294 155 101 203 319 294 101 245 203 125 206 203 206 294 319 206 203 318 319 39 71 178 165 318 125 203 206 206 294 192 203 270 197 214 174 197 214 284 270 270 285 233 214 214 42 272 43 238 133 159 199 193 333 136 56 109 98 91 311 109 98 311 105 216 248 256 135 322 230 148 320 48 284 214 270 213 146 223 157 179 178 13 166 135 204 186 256 39 26 166 129 75 87 329 83 144 307 190 146 302 225 271 269 41 68 147 63 307 146 169 190 84 236 149 64 79 218 88 147 158 171 324 30 170 249 89 116 171 324 30 323 170 249 116 117 75 197 67 83 197 75 329 83 178 165 0 18 314 25 4 184 114 103 176 156 169 325 86 273 184 138 315 50 67 57 284 221 218 189 147 68 154 204 316 143 135 242 120 232 4 327 184 20 167 49 50 59 304 143 216 135 268 217 263 255 75 161 60 309 135 232 137 248 135 186 232 256 183 143 154 91 278 231 237 274 278 187 219 182 41 22 28 33 174 175 309 55 45 36 43 174 321 322 125 148 163 214 36 174 204 256 124 186 174 309 197 261 17 27 138 24 138 17 24 10 36 163 174 45 214 233 270 163 214 310 276 271 171 317 335 152 197 57 83 329 171 30 158 317 274 195 219 187 135 137 308 118 135 118 308 125 304 135 204 143 304 204 154 143 230 89 148 170 249 89 148 230 189 148 215 218 192 294 155 203 191 292 204 316 151 289 250 187 301 151 250 187 218 189 282 191 157 177 333 56 40 177 56 333 148 170 296 320 131 69 76 196 29 39 18 165 138 8 205 10 153 138 8 205 323 153 8 7 205 7 8 153 14 7 153 21 14 7 15 153 257 92 249 218 218 257 209 249 323 153 158 8 324 8 323 158 180 251 131 196 240 201 91 154 120 124 137 232 104 274 297 134 279 53 129 190 309 67 75 197 202 325 169 273 171 30 269 323 152 269 171 30 323 30 269 19 10 138 17 16 163 158 138 317 47 161 35 45 135 118 143 216 216 143 304 115 41 184 22 138 68 70 218 189 228 242 135 232 226 293 266 212 293 164 212 226 276 225 330 233 268 246 217 255 156 88 79 209 171 158 323 163 7 11 15 153 214 272 310 43 257 275 92 218 196 326 69 76 47 44 35 161 309 197 75 174 278 237 231 110 232 124 137 248 192 203 277 245 315 50 331 184 245 162 143 203 218 189 70 282 104 332 244 274 181 191 292 74 335 36 171 152 214 36 271 163 214 310 271 36 335 36 163 171 50 184 49 331 43 284 52 197 43 36 214 174 202 229 273 169 173 149 260 236 185 149 173 236 3 29 0 165 74 191 63 181 189 191 63 74 292 135 228 215 251 69 131 196 278 182 264 187 237 264 278 182 297 274 139 134 180 54 141 251 148 277 170 89 148 230 170 320 304 240 255 183 196 185 211 180 331 165 49 51 88 156 249 209 226 279 229 220 218 89 249 88 229 220 222 226 237 231 244 274 27 138 31 16 304 255 217 183 162 189 71 89 178 38 2 165 227 216 256 304 274 278 139 187 9 16 138 10 43 310 214 36 217 300 263 200 200 208 300 263 285 272 214 42 244 231 104 274 245 125 321 206 11 16 153 9 11 153 7 9 180 141 252 199 34 238 159 199 285 233 214 330 15 153 11 16 23 31 153 15 204 215 292 191 6 153 7 21 242 148 92 215 255 240 109 183 15 31 153 16 14 153 23 21 196 77 211 172 304 265 256 227 193 157 290 146 197 284 57 270 185 54 243 258 230 242 106 120 106 242 232 120 228 242 232 106 102 230 242 106 102 242 228 106 268 128 121 246 45 175 161 174 271 214 163 233 271 163 269 233 304 265 227 247 129 239 279 253 307 166 169 146 161 312 176 79 226 279 253 129 249 257 99 92 45 174 52 175 148 125 321 245 22 41 138 33 48 214 43 42 48 280 42 43 296 192 277 245 120 117 207 230 249 209 99 257 182 187 254 264 96 237 244 219 336 211 241 77 77 241 87 211 185 196 243 251 180 251 141 131 54 185 243 251 141 133 199 131 141 133 238 199 54 180 141 252 229 273 169 222 165 38 314 184 200 300 208 121 228 92 215 242 243 196 65 251 65 243 66 196 160 253 234 239 267 226 169 222 284 67 221 261 219 187 278 274 46 40 73 179 109 240 91 183 246 300 217 200 165 194 178 38 10 138 20 24 314 25 184 38 43 45 174 52 165 49 38 184 41 29 184 165 135 248 118 216 20 32 24 138 20 138 327 184 185 173 172 236 328 179 46 38 185 172 211 236 211 87 77 326 195 179 178 38 38 179 46 195 252 238 34 199 145 215 189 148 189 145 191 215 148 249 92 218 65 69 251 196 173 258 185 172 185 259 173 149 148 230 242 249 180 185 251 196 332 219 244 274 251 69 133 131 251 133 141 131 182 219 237 96 264 250 278 187 66 77 196 172 288 266 267 226 226 253 160 129 226 129 160 164 148 242 92 249 192 155 277 203 226 279 287 253 198 284 57 221 284 57 283 198 205 9 153 138 57 284 283 291 227 247 263 304 206 192 245 203 121 300 246 200 121 268 246 300 226 253 303 160 263 217 304 255 170 230 249 117 230 207 249 117 173 259 185 258 289 134 139 187 102 242 249 92 265 208 124 227 212 164 169 226 293 226 303 160 226 160 293 164 149 236 185 64 197 67 284 261 236 260 84 149 271 233 225 276 141 238 252 199 244 332 188 219 135 137 118 248 66 196 69 65 77 326 196 211 69 77 196 66 208 227 265 247 230 249 207 295 264 262 298 250 256 248 124 232 284 283 280 198 284 198 280 52 193 290 157 56 227 304 263 115 288 226 220 293 146 213 307 157 146 290 223 157 226 253 287 303 218 79 70 68 52 284 198 221 300 217 263 268 220 287 303 226 194 178 195 145 226 212 267 169 64 306 91 132 266 212 267 226 231 297 104 274 275 292 92 215 292 275 74 191 191 215 292 275 267 288 226 222 299 276 271 225 226 279 169 229 169 229 222 226 99 249 168 156 172 211 196 185 242 102 228 92 156 119 114 116 189 68 70 63 147 68 189 63 256 265 124 227 271 302 150 305 256 124 186 232 208 247 263 227 237 182 278 219 218 275 92 215 250 278 289 298 305 302 299 271 299 302 225 271 211 77 336 260 211 260 336 84 13 179 46 328 172 173 260 236 2 38 314 165 74 70 63 189 2 178 13 328 61 164 212 293 211 236 84 64 164 61 160 293 187 140 182 254 224 223 157 213 135 248 256 232 257 282 275 218 278 110 231 139 170 117 320 230 88 79 147 235 56 177 213 157 56 177 37 213 66 172 196 243 243 172 196 185 254 301 262 187 54 149 185 64 230 242 120 322 286 245 89 277 330 214 276 233 272 330 214 276 249 99 168 207 295 92 249 99 268 128 246 255 272 330 276 299 313 3 0 165 188 96 244 219 187 289 250 278 264 250 298 278 325 86 162 169 293 266 288 226 290 224 157 56 160 303 61 234 293 303 61 160 222 226 220 288 301 187 250 262 152 150 269 281 282 218 79 70 237 278 274 219 303 253 287 234 277 155 286 203 191 282 218 275 74 191 275 282 52 174 197 58 58 55 52 174 152 271 150 281 48 214 42 285 281 150 302 305 281 271 150 305 211 172 77 260 52 284 221 58 74 282 70 189 14 153 15 23 74 282 189 191 54 259 185 149 185 259 54 258 218 79 257 282 102 242 230 249 237 264 110 278 228 292 215 92 148 92 215 218 330 272 214 285 174 309 261 55 58 55 174 261 52 284 58 197 218 79 209 257 185 258 243 172 289 278 139 110 139 278 289 187 118 125 143 123 300 246 217 268 290 223 157 224 230 102 249 295 4 184 25 32 43 174 214 197 197 309 67 261 270 329 197 174 211 260 84 236 172 260 211 236 67 57 83 197 295 99 249 207 200 227 208 263 329 197 57 270 264 298 110 278 264 254 262 187 279 287 220 226 106 102 230 295 207 230 295 106 284 261 221 58 287 253 239 234 1 13 166 12 293 226 220 303 274 231 297 139 298 278 289 110 287 279 239 253 194 142 316 167 132 91 311 201 295 102 249 92 112 151 301 187 301 254 112 187 9 7 205 153 291 284 283 280 291 284 280 48 293 61 266 212 284 48 291 270 224 213 157 56 123 203 318 125 150 302 269 281 160 253 303 234 157 146 166 307 60 41 33 161 286 89 245 162 166 178 39 129 179 166 40 333 307 177 157 213 334 179 73 40 328 38 178 179 195 38 82 46 40 166 13 12 174 55 52 175 320 321 296 148 120 135 308 322 322 117 230 320 78 195 82 46 307 26 129 166 119 114 176 156 103 88 75 161 103 176 97 108 116 103 156 88 195 104 111 134 58 261 174 197 111 143 195 134 166 178 18 39 270 233 269 163 4 314 2 25 25 2 38 314 5 29 3 184 29 72 165 147 71 189 165 72 163 214 174 270 163 270 180 126 322 135 308 125 217 255 109 183 91 82 183 143 163 180 138 153 163 323 153 158 2 178 1 13 0 1 2 178 156 176 79 103 176 161 103 97 13 1 166 178 184 4 5 210 184 138 327 210 93 162 86 95 29 5 22 184 165 2 313 314 161 45 47 175 331 184 49 165 13 179 40 46 195 38 194 59 32 25 59 184 59 184 25 38 316 204 191 145 271 269 163 171 22 33 138 317 304 115 143 183 111 82 195 143 120 117 230 322 320 322 321 148 242 322 230 148 296 148 245 277 296 192 245 321 148 321 296 245 177 166 12 37 166 12 40 177 158 323 324 171 323 126 163 153 59 195 38 82 184 59 32 50 165 63 189 145 147 63 189 165 210 327 8 138 138 10 20 327 38 178 2 328 328 13 179 178 78 46 332 195 73 179 219 127 330 276 299 225 48 284 280 43 269 163 126 270 276 310 214 272 179 73 219 334 6 153 126 323 323 126 6 19 85 164 71 178 72 39 29 165 71 189 72 89 286 71 89 162 189 162 245 89 104 111 82 195 333 334 179 162 140 219 187 182 334 179 40 333 163 35 335 317 271 36 171 163 163 171 158 317 163 317 335 171 0 165 178 2 0 313 165 2 26 166 12 1">
      <contact friction="0.5" selfcollide="none"/>
      <elasticity young="50000" poisson="0.4" damping="0.001"/>
    </flex>
  </deformable>

  <tendon>
    <spatial name="skin_0" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_0"/>
      <site site="skin_0"/>
    </spatial>
    <spatial name="skin_1" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_1"/>
      <site site="skin_1"/>
    </spatial>
    <spatial name="skin_2" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_2"/>
      <site site="skin_2"/>
    </spatial>
    <spatial name="skin_3" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_3"/>
      <site site="skin_3"/>
    </spatial>
    <spatial name="skin_4" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_4"/>
      <site site="skin_4"/>
    </spatial>
    <spatial name="skin_5" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_5"/>
      <site site="skin_5"/>
    </spatial>
    <spatial name="skin_6" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_6"/>
      <site site="skin_6"/>
    </spatial>
    <spatial name="skin_7" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_7"/>
      <site site="skin_7"/>
    </spatial>
    <spatial name="skin_8" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_8"/>
      <site site="skin_8"/>
    </spatial>
    <spatial name="skin_9" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_9"/>
      <site site="skin_9"/>
    </spatial>
    <spatial name="skin_10" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_10"/>
      <site site="skin_10"/>
    </spatial>
    <spatial name="skin_11" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_11"/>
      <site site="skin_11"/>
    </spatial>
    <spatial name="skin_12" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_12"/>
      <site site="skin_12"/>
    </spatial>
    <spatial name="skin_13" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_13"/>
      <site site="skin_13"/>
    </spatial>
    <spatial name="skin_14" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_14"/>
      <site site="skin_14"/>
    </spatial>
    <spatial name="skin_15" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_15"/>
      <site site="skin_15"/>
    </spatial>
    <spatial name="skin_16" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_16"/>
      <site site="skin_16"/>
    </spatial>
    <spatial name="skin_17" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_17"/>
      <site site="skin_17"/>
    </spatial>
    <spatial name="skin_18" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_18"/>
      <site site="skin_18"/>
    </spatial>
    <spatial name="skin_19" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_19"/>
      <site site="skin_19"/>
    </spatial>
    <spatial name="skin_20" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_20"/>
      <site site="skin_20"/>
    </spatial>
    <spatial name="skin_21" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_21"/>
      <site site="skin_21"/>
    </spatial>
    <spatial name="skin_22" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_22"/>
      <site site="skin_22"/>
    </spatial>
    <spatial name="skin_23" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_23"/>
      <site site="skin_23"/>
    </spatial>
    <spatial name="skin_24" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_24"/>
      <site site="skin_24"/>
    </spatial>
    <spatial name="skin_25" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_25"/>
      <site site="skin_25"/>
    </spatial>
    <spatial name="skin_26" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_26"/>
      <site site="skin_26"/>
    </spatial>
    <spatial name="skin_27" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_27"/>
      <site site="skin_27"/>
    </spatial>
    <spatial name="skin_28" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_28"/>
      <site site="skin_28"/>
    </spatial>
    <spatial name="skin_29" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_29"/>
      <site site="skin_29"/>
    </spatial>
    <spatial name="skin_30" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_30"/>
      <site site="skin_30"/>
    </spatial>
    <spatial name="skin_31" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_31"/>
      <site site="skin_31"/>
    </spatial>
    <spatial name="skin_32" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_32"/>
      <site site="skin_32"/>
    </spatial>
    <spatial name="skin_33" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_33"/>
      <site site="skin_33"/>
    </spatial>
    <spatial name="skin_34" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_34"/>
      <site site="skin_34"/>
    </spatial>
    <spatial name="skin_35" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_35"/>
      <site site="skin_35"/>
    </spatial>
    <spatial name="skin_36" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_36"/>
      <site site="skin_36"/>
    </spatial>
    <spatial name="skin_37" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_37"/>
      <site site="skin_37"/>
    </spatial>
    <spatial name="skin_38" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_38"/>
      <site site="skin_38"/>
    </spatial>
    <spatial name="skin_39" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_39"/>
      <site site="skin_39"/>
    </spatial>
    <spatial name="skin_40" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_40"/>
      <site site="skin_40"/>
    </spatial>
    <spatial name="skin_41" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_41"/>
      <site site="skin_41"/>
    </spatial>
    <spatial name="skin_42" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_42"/>
      <site site="skin_42"/>
    </spatial>
    <spatial name="skin_43" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_43"/>
      <site site="skin_43"/>
    </spatial>
    <spatial name="skin_44" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_44"/>
      <site site="skin_44"/>
    </spatial>
    <spatial name="skin_45" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_45"/>
      <site site="skin_45"/>
    </spatial>
    <spatial name="skin_46" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_46"/>
      <site site="skin_46"/>
    </spatial>
    <spatial name="skin_47" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_47"/>
      <site site="skin_47"/>
    </spatial>
    <spatial name="skin_48" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_48"/>
      <site site="skin_48"/>
    </spatial>
    <spatial name="skin_49" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_49"/>
      <site site="skin_49"/>
    </spatial>
    <spatial name="skin_50" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_50"/>
      <site site="skin_50"/>
    </spatial>
    <spatial name="skin_51" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_51"/>
      <site site="skin_51"/>
    </spatial>
    <spatial name="skin_52" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_52"/>
      <site site="skin_52"/>
    </spatial>
    <spatial name="skin_53" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_53"/>
      <site site="skin_53"/>
    </spatial>
    <spatial name="skin_54" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_54"/>
      <site site="skin_54"/>
    </spatial>
    <spatial name="skin_55" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_55"/>
      <site site="skin_55"/>
    </spatial>
    <spatial name="skin_56" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_56"/>
      <site site="skin_56"/>
    </spatial>
    <spatial name="skin_57" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_57"/>
      <site site="skin_57"/>
    </spatial>
    <spatial name="skin_58" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_58"/>
      <site site="skin_58"/>
    </spatial>
    <spatial name="skin_59" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_59"/>
      <site site="skin_59"/>
    </spatial>
    <spatial name="skin_60" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_60"/>
      <site site="skin_60"/>
    </spatial>
    <spatial name="skin_61" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_61"/>
      <site site="skin_61"/>
    </spatial>
    <spatial name="skin_62" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_62"/>
      <site site="skin_62"/>
    </spatial>
    <spatial name="skin_63" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_63"/>
      <site site="skin_63"/>
    </spatial>
    <spatial name="skin_64" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_64"/>
      <site site="skin_64"/>
    </spatial>
    <spatial name="skin_65" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_65"/>
      <site site="skin_65"/>
    </spatial>
    <spatial name="skin_66" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_66"/>
      <site site="skin_66"/>
    </spatial>
    <spatial name="skin_67" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_67"/>
      <site site="skin_67"/>
    </spatial>
    <spatial name="skin_68" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_68"/>
      <site site="skin_68"/>
    </spatial>
    <spatial name="skin_69" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_69"/>
      <site site="skin_69"/>
    </spatial>
    <spatial name="skin_70" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_70"/>
      <site site="skin_70"/>
    </spatial>
    <spatial name="skin_71" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_71"/>
      <site site="skin_71"/>
    </spatial>
    <spatial name="skin_72" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_72"/>
      <site site="skin_72"/>
    </spatial>
    <spatial name="skin_73" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_73"/>
      <site site="skin_73"/>
    </spatial>
    <spatial name="skin_74" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_74"/>
      <site site="skin_74"/>
    </spatial>
    <spatial name="skin_75" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_75"/>
      <site site="skin_75"/>
    </spatial>
    <spatial name="skin_76" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_76"/>
      <site site="skin_76"/>
    </spatial>
    <spatial name="skin_77" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_77"/>
      <site site="skin_77"/>
    </spatial>
    <spatial name="skin_78" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_78"/>
      <site site="skin_78"/>
    </spatial>
    <spatial name="skin_79" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_79"/>
      <site site="skin_79"/>
    </spatial>
    <spatial name="skin_80" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_80"/>
      <site site="skin_80"/>
    </spatial>
    <spatial name="skin_81" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_81"/>
      <site site="skin_81"/>
    </spatial>
    <spatial name="skin_82" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_82"/>
      <site site="skin_82"/>
    </spatial>
    <spatial name="skin_83" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_83"/>
      <site site="skin_83"/>
    </spatial>
    <spatial name="skin_84" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_84"/>
      <site site="skin_84"/>
    </spatial>
    <spatial name="skin_85" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_85"/>
      <site site="skin_85"/>
    </spatial>
    <spatial name="skin_86" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_86"/>
      <site site="skin_86"/>
    </spatial>
    <spatial name="skin_87" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_87"/>
      <site site="skin_87"/>
    </spatial>
    <spatial name="skin_88" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_88"/>
      <site site="skin_88"/>
    </spatial>
    <spatial name="skin_89" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_89"/>
      <site site="skin_89"/>
    </spatial>
    <spatial name="skin_90" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_90"/>
      <site site="skin_90"/>
    </spatial>
    <spatial name="skin_91" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_91"/>
      <site site="skin_91"/>
    </spatial>
    <spatial name="skin_92" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_92"/>
      <site site="skin_92"/>
    </spatial>
    <spatial name="skin_93" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_93"/>
      <site site="skin_93"/>
    </spatial>
    <spatial name="skin_94" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_94"/>
      <site site="skin_94"/>
    </spatial>
    <spatial name="skin_95" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_95"/>
      <site site="skin_95"/>
    </spatial>
    <spatial name="skin_96" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_96"/>
      <site site="skin_96"/>
    </spatial>
    <spatial name="skin_97" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_97"/>
      <site site="skin_97"/>
    </spatial>
    <spatial name="skin_98" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_98"/>
      <site site="skin_98"/>
    </spatial>
    <spatial name="skin_99" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_99"/>
      <site site="skin_99"/>
    </spatial>
    <spatial name="skin_100" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_100"/>
      <site site="skin_100"/>
    </spatial>
    <spatial name="skin_101" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_101"/>
      <site site="skin_101"/>
    </spatial>
    <spatial name="skin_102" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_102"/>
      <site site="skin_102"/>
    </spatial>
    <spatial name="skin_103" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_103"/>
      <site site="skin_103"/>
    </spatial>
    <spatial name="skin_104" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_104"/>
      <site site="skin_104"/>
    </spatial>
    <spatial name="skin_105" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_105"/>
      <site site="skin_105"/>
    </spatial>
    <spatial name="skin_106" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_106"/>
      <site site="skin_106"/>
    </spatial>
    <spatial name="skin_107" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_107"/>
      <site site="skin_107"/>
    </spatial>
    <spatial name="skin_108" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_108"/>
      <site site="skin_108"/>
    </spatial>
    <spatial name="skin_109" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_109"/>
      <site site="skin_109"/>
    </spatial>
    <spatial name="skin_110" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_110"/>
      <site site="skin_110"/>
    </spatial>
    <spatial name="skin_111" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_111"/>
      <site site="skin_111"/>
    </spatial>
    <spatial name="skin_112" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_112"/>
      <site site="skin_112"/>
    </spatial>
    <spatial name="skin_113" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_113"/>
      <site site="skin_113"/>
    </spatial>
    <spatial name="skin_114" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_114"/>
      <site site="skin_114"/>
    </spatial>
    <spatial name="skin_115" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_115"/>
      <site site="skin_115"/>
    </spatial>
    <spatial name="skin_116" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_116"/>
      <site site="skin_116"/>
    </spatial>
    <spatial name="skin_117" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_117"/>
      <site site="skin_117"/>
    </spatial>
    <spatial name="skin_118" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_118"/>
      <site site="skin_118"/>
    </spatial>
    <spatial name="skin_119" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_119"/>
      <site site="skin_119"/>
    </spatial>
    <spatial name="skin_120" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_120"/>
      <site site="skin_120"/>
    </spatial>
    <spatial name="skin_121" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_121"/>
      <site site="skin_121"/>
    </spatial>
    <spatial name="skin_122" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_122"/>
      <site site="skin_122"/>
    </spatial>
    <spatial name="skin_123" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_123"/>
      <site site="skin_123"/>
    </spatial>
    <spatial name="skin_124" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_124"/>
      <site site="skin_124"/>
    </spatial>
    <spatial name="skin_125" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_125"/>
      <site site="skin_125"/>
    </spatial>
    <spatial name="skin_126" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_126"/>
      <site site="skin_126"/>
    </spatial>
    <spatial name="skin_127" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_127"/>
      <site site="skin_127"/>
    </spatial>
    <spatial name="skin_128" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_128"/>
      <site site="skin_128"/>
    </spatial>
    <spatial name="skin_129" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_129"/>
      <site site="skin_129"/>
    </spatial>
    <spatial name="skin_130" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_130"/>
      <site site="skin_130"/>
    </spatial>
    <spatial name="skin_131" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_131"/>
      <site site="skin_131"/>
    </spatial>
    <spatial name="skin_132" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_132"/>
      <site site="skin_132"/>
    </spatial>
    <spatial name="skin_133" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_133"/>
      <site site="skin_133"/>
    </spatial>
    <spatial name="skin_134" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_134"/>
      <site site="skin_134"/>
    </spatial>
    <spatial name="skin_135" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_135"/>
      <site site="skin_135"/>
    </spatial>
    <spatial name="skin_136" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_136"/>
      <site site="skin_136"/>
    </spatial>
    <spatial name="skin_137" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_137"/>
      <site site="skin_137"/>
    </spatial>
    <spatial name="skin_138" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_138"/>
      <site site="skin_138"/>
    </spatial>
    <spatial name="skin_139" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_139"/>
      <site site="skin_139"/>
    </spatial>
    <spatial name="skin_140" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_140"/>
      <site site="skin_140"/>
    </spatial>
    <spatial name="skin_141" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_141"/>
      <site site="skin_141"/>
    </spatial>
    <spatial name="skin_142" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_142"/>
      <site site="skin_142"/>
    </spatial>
    <spatial name="skin_143" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_143"/>
      <site site="skin_143"/>
    </spatial>
    <spatial name="skin_144" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_144"/>
      <site site="skin_144"/>
    </spatial>
    <spatial name="skin_145" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_145"/>
      <site site="skin_145"/>
    </spatial>
    <spatial name="skin_146" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_146"/>
      <site site="skin_146"/>
    </spatial>
    <spatial name="skin_147" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_147"/>
      <site site="skin_147"/>
    </spatial>
    <spatial name="skin_148" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_148"/>
      <site site="skin_148"/>
    </spatial>
    <spatial name="skin_149" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_149"/>
      <site site="skin_149"/>
    </spatial>
    <spatial name="skin_150" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_150"/>
      <site site="skin_150"/>
    </spatial>
    <spatial name="skin_151" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_151"/>
      <site site="skin_151"/>
    </spatial>
    <spatial name="skin_152" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_152"/>
      <site site="skin_152"/>
    </spatial>
    <spatial name="skin_153" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_153"/>
      <site site="skin_153"/>
    </spatial>
    <spatial name="skin_154" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_154"/>
      <site site="skin_154"/>
    </spatial>
    <spatial name="skin_155" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_155"/>
      <site site="skin_155"/>
    </spatial>
    <spatial name="skin_156" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_156"/>
      <site site="skin_156"/>
    </spatial>
    <spatial name="skin_157" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_157"/>
      <site site="skin_157"/>
    </spatial>
    <spatial name="skin_158" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_158"/>
      <site site="skin_158"/>
    </spatial>
    <spatial name="skin_159" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_159"/>
      <site site="skin_159"/>
    </spatial>
    <spatial name="skin_160" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_160"/>
      <site site="skin_160"/>
    </spatial>
    <spatial name="skin_161" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_161"/>
      <site site="skin_161"/>
    </spatial>
    <spatial name="skin_162" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_162"/>
      <site site="skin_162"/>
    </spatial>
    <spatial name="skin_163" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_163"/>
      <site site="skin_163"/>
    </spatial>
    <spatial name="skin_164" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_164"/>
      <site site="skin_164"/>
    </spatial>
    <spatial name="skin_165" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_165"/>
      <site site="skin_165"/>
    </spatial>
    <spatial name="skin_166" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_166"/>
      <site site="skin_166"/>
    </spatial>
    <spatial name="skin_167" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_167"/>
      <site site="skin_167"/>
    </spatial>
    <spatial name="skin_168" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_168"/>
      <site site="skin_168"/>
    </spatial>
    <spatial name="skin_169" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_169"/>
      <site site="skin_169"/>
    </spatial>
    <spatial name="skin_170" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_170"/>
      <site site="skin_170"/>
    </spatial>
    <spatial name="skin_171" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_171"/>
      <site site="skin_171"/>
    </spatial>
    <spatial name="skin_172" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_172"/>
      <site site="skin_172"/>
    </spatial>
    <spatial name="skin_173" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_173"/>
      <site site="skin_173"/>
    </spatial>
    <spatial name="skin_174" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_174"/>
      <site site="skin_174"/>
    </spatial>
    <spatial name="skin_175" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_175"/>
      <site site="skin_175"/>
    </spatial>
    <spatial name="skin_176" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_176"/>
      <site site="skin_176"/>
    </spatial>
    <spatial name="skin_177" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_177"/>
      <site site="skin_177"/>
    </spatial>
    <spatial name="skin_178" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_178"/>
      <site site="skin_178"/>
    </spatial>
    <spatial name="skin_179" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_179"/>
      <site site="skin_179"/>
    </spatial>
    <spatial name="skin_180" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_180"/>
      <site site="skin_180"/>
    </spatial>
    <spatial name="skin_181" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_181"/>
      <site site="skin_181"/>
    </spatial>
    <spatial name="skin_182" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_182"/>
      <site site="skin_182"/>
    </spatial>
    <spatial name="skin_183" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_183"/>
      <site site="skin_183"/>
    </spatial>
    <spatial name="skin_184" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_184"/>
      <site site="skin_184"/>
    </spatial>
    <spatial name="skin_185" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_185"/>
      <site site="skin_185"/>
    </spatial>
    <spatial name="skin_186" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_186"/>
      <site site="skin_186"/>
    </spatial>
    <spatial name="skin_187" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_187"/>
      <site site="skin_187"/>
    </spatial>
    <spatial name="skin_188" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_188"/>
      <site site="skin_188"/>
    </spatial>
    <spatial name="skin_189" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_189"/>
      <site site="skin_189"/>
    </spatial>
    <spatial name="skin_190" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_190"/>
      <site site="skin_190"/>
    </spatial>
    <spatial name="skin_191" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_191"/>
      <site site="skin_191"/>
    </spatial>
    <spatial name="skin_192" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_192"/>
      <site site="skin_192"/>
    </spatial>
    <spatial name="skin_193" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_193"/>
      <site site="skin_193"/>
    </spatial>
    <spatial name="skin_194" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_194"/>
      <site site="skin_194"/>
    </spatial>
    <spatial name="skin_195" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_195"/>
      <site site="skin_195"/>
    </spatial>
    <spatial name="skin_196" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_196"/>
      <site site="skin_196"/>
    </spatial>
    <spatial name="skin_197" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_197"/>
      <site site="skin_197"/>
    </spatial>
    <spatial name="skin_198" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_198"/>
      <site site="skin_198"/>
    </spatial>
    <spatial name="skin_199" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_199"/>
      <site site="skin_199"/>
    </spatial>
    <spatial name="skin_200" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_200"/>
      <site site="skin_200"/>
    </spatial>
    <spatial name="skin_201" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_201"/>
      <site site="skin_201"/>
    </spatial>
    <spatial name="skin_202" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_202"/>
      <site site="skin_202"/>
    </spatial>
    <spatial name="skin_203" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_203"/>
      <site site="skin_203"/>
    </spatial>
    <spatial name="skin_204" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_204"/>
      <site site="skin_204"/>
    </spatial>
    <spatial name="skin_205" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_205"/>
      <site site="skin_205"/>
    </spatial>
    <spatial name="skin_206" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_206"/>
      <site site="skin_206"/>
    </spatial>
    <spatial name="skin_207" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_207"/>
      <site site="skin_207"/>
    </spatial>
    <spatial name="skin_208" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_208"/>
      <site site="skin_208"/>
    </spatial>
    <spatial name="skin_209" group="4" limited="true" range="0 0.02" width="0.0008" stiffness="500" damping="2" rgba="0.2 0.5 1 1" springlength="0">
      <site site="anchor_209"/>
      <site site="skin_209"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="jaw" joint="jaw" ctrlrange="0 0.523599" ctrllimited="true" forcelimited="true" forcerange="-30 30" input="pos" biastype="affine" gainprm="200" biasprm="0 -200 -4"/>
  </actuator>
</mujoco>
