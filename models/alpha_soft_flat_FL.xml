<mujoco model="scarab_alpha">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="2400" nconmax="400"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="1024" offsamples="2"/>
  </visual>
  <default class="main">
    <joint armature="0.01" damping="0.3"/>
    <geom friction="0.9 0.005 0.0001"/>
    <general forcelimited="true" forcerange="-4 4" biastype="affine" gainprm="20 0 0 0 0 0 0 0 0 0" biasprm="0 -20 0 0 0 0 0 0 0 0"/>
    <default class="robot">
      <geom contype="2" material="leg"/>
    </default>
  </default>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.55 0.7 0.85" rgb2="0.12 0.16 0.24" width="256" height="1536"/>
    <texture type="2d" name="grid" builtin="checker" rgb1="0.62 0.56 0.47" rgb2="0.55 0.49 0.4" width="512" height="512"/>
    <texture type="2d" name="ballskin" builtin="checker" rgb1="0.85 0.2 0.15" rgb2="0.95 0.8 0.2" width="256" height="256"/>
    <material name="floor" texture="grid" texuniform="true" texrepeat="8 8"/>
    <material name="ball" texture="ballskin"/>
    <material name="shell" rgba="0.15 0.15 0.17 1"/>
    <material name="leg" rgba="0.25 0.25 0.28 1"/>
    <material name="foot" rgba="0.1 0.1 0.1 1"/>
    <material name="tarsus" rgba="0.2 0.55 0.9 1"/>
    <material name="softpad" rgba="0.9 0.5 0.1 1"/>
  </asset>
  <worldbody>
    <geom name="floor" size="0 0 0.05" type="plane" friction="0.7 0.005 0.0001" material="floor"/>
    <light pos="0 0 6" dir="0.188144 0.282216 -0.940721" directional="true" diffuse="0.8 0.8 0.8"/>
    <light pos="0 0 6" dir="-0.282216 -0.188144 -0.940721" directional="true" castshadow="false" diffuse="0.3 0.3 0.3"/>
    <body name="ball" pos="0 0 0.3">
      <inertial pos="0 0 0" mass="2" diaginertia="0.12 0.12 0.12"/>
      <joint name="ball_free" type="free" armature="0" damping="0"/>
      <geom name="ball" size="0.3" friction="0.8 0.005 0.0001" solmix="1000" solref="0.03 0.6" solimp="0.9 0.97 0.01 0.5 2" mass="0" material="ball"/>
    </body>
    <body name="torso" childclass="robot" pos="0.55 0 0.4">
      <joint name="torso_free" type="free" armature="0" damping="0"/>
      <geom name="thorax" size="0.068777 0.08 0.035" type="box" mass="1.551" material="shell"/>
      <geom name="head" size="0.028311 0.056 0.028" pos="0.097088 0 0" type="box" mass="0.282" material="shell"/>
      <geom name="abdomen" size="0.077912 0.09 0.035" pos="-0.139389 0 -0.032927" quat="0.976296 0 -0.21644 0" type="box" mass="0.987" material="shell"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <body name="L1_coxa" pos="0.087 0.082 -0.017" quat="0.889393 -0.0540106 -0.259324 0.372578">
        <joint name="L1_BC" pos="0 0 0" axis="0 0 -1" range="-0.4 1.606"/>
        <geom size="0.012 0.037219" pos="0.037219 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
        <body name="L1_femur" pos="0.074438 0 0">
          <joint name="L1_CF" pos="0 0 0" axis="0 -1 0" range="-1.858 -0.499"/>
          <geom size="0.012 0.0490202" pos="0.0490202 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
          <body name="L1_tibia" pos="0.0980403 0 0">
            <joint name="L1_FT" pos="0 0 0" axis="0 -1 0" range="-1.606 1.606"/>
            <geom size="0.0096 0.0709582" pos="0.0709582 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
            <body name="L1_tarsus" pos="0.141916 0 0">
              <joint name="L1_tarsus_passive" pos="0 0 0" axis="0 -1 0" stiffness="1.5" range="-0.610865 0.610865" armature="0.0001" damping="0.05"/>
              <geom size="0.0072 0.025" pos="0.025 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.015" material="tarsus"/>
              <geom name="L1_foot" size="0.0144 0.035" pos="0.05 0 0" quat="0.707107 0.707107 0 0" type="capsule" friction="1.1 0.005 0.0001" mass="0.015" material="tarsus"/>
            </body>
          </body>
        </body>
      </body>
      <body name="L2_coxa" pos="-0.003 0.082 -0.017" quat="0.70507 0.346584 0.616344 0.0536333">
        <joint name="L2_BC" pos="0 0 0" axis="0 0 -1" range="-0.262 0.421"/>
        <geom size="0.012 0.0320749" pos="0.0320749 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
        <body name="L2_femur" pos="0.0641499 0 0">
          <joint name="L2_CF" pos="0 0 0" axis="0 -1 0" range="-1.606 0.035"/>
          <geom size="0.012 0.0639986" pos="0.0639986 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
          <body name="L2_tibia" pos="0.127997 0 0">
            <joint name="L2_FT" pos="0 0 0" axis="0 -1 0" range="-1.606 1.606"/>
            <geom size="0.0096 0.0562824" pos="0.0562824 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
            <geom name="L2_foot" size="0.018" pos="0.112565 0 0" mass="0.005" material="foot"/>
          </body>
        </body>
      </body>
      <body name="L3_coxa" pos="-0.087 0.082 -0.017" quat="0.461283 -0.0505564 0.531603 0.708562">
        <joint name="L3_BC" pos="0 0 0" axis="0 0 -1" range="-1.336 0.207"/>
        <geom size="0.012 0.0614265" pos="0.0614265 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
        <body name="L3_femur" pos="0.122853 0 0">
          <joint name="L3_CF" pos="0 0 0" axis="0 -1 0" range="-1.606 0.035"/>
          <geom size="0.012 0.0700504" pos="0.0700504 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
          <body name="L3_tibia" pos="0.140101 0 0">
            <joint name="L3_FT" pos="0 0 0" axis="0 -1 0" range="-1.606 1.606"/>
            <geom size="0.0096 0.0839697" pos="0.0839697 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
            <geom name="L3_foot" size="0.018" pos="0.167939 0 0" mass="0.005" material="foot"/>
          </body>
        </body>
      </body>
      <body name="R1_coxa" pos="0.087 -0.082 -0.017" quat="0.889393 0.0540106 -0.259324 -0.372578">
        <joint name="R1_BC" pos="0 0 0" axis="0 0 1" range="-0.4 1.606"/>
        <geom size="0.012 0.037219" pos="0.037219 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
        <body name="R1_femur" pos="0.074438 0 0">
          <joint name="R1_CF" pos="0 0 0" axis="0 -1 0" range="-1.858 -0.499"/>
          <geom size="0.012 0.0490202" pos="0.0490202 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
          <body name="R1_tibia" pos="0.0980403 0 0">
            <joint name="R1_FT" pos="0 0 0" axis="0 -1 0" range="-1.606 1.606"/>
            <geom size="0.0096 0.0709582" pos="0.0709582 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
            <body name="R1_tarsus" pos="0.141916 0 0">
              <joint name="R1_tarsus_passive" pos="0 0 0" axis="0 -1 0" stiffness="1.5" range="-0.610865 0.610865" armature="0.0001" damping="0.05"/>
              <geom size="0.0072 0.025" pos="0.025 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.015" material="tarsus"/>
              <geom name="R1_foot" size="0.0144 0.035" pos="0.05 0 0" quat="0.707107 0.707107 0 0" type="capsule" friction="1.1 0.005 0.0001" mass="0.015" material="tarsus"/>
            </body>
          </body>
        </body>
      </body>
      <body name="R2_coxa" pos="-0.003 -0.082 -0.017" quat="0.70507 -0.346584 0.616344 -0.0536333">
        <joint name="R2_BC" pos="0 0 0" axis="0 0 1" range="-0.262 0.421"/>
        <geom size="0.012 0.0320749" pos="0.0320749 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
        <body name="R2_femur" pos="0.0641499 0 0">
          <joint name="R2_CF" pos="0 0 0" axis="0 -1 0" range="-1.606 0.035"/>
          <geom size="0.012 0.0639986" pos="0.0639986 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
          <body name="R2_tibia" pos="0.127997 0 0">
            <joint name="R2_FT" pos="0 0 0" axis="0 -1 0" range="-1.606 1.606"/>
            <geom size="0.0096 0.0562824" pos="0.0562824 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
            <geom name="R2_foot" size="0.018" pos="0.112565 0 0" mass="0.005" material="foot"/>
          </body>
        </body>
      </body>
      <body name="R3_coxa" pos="-0.087 -0.082 -0.017" quat="0.461283 0.0505564 0.531603 -0.708562">
        <joint name="R3_BC" pos="0 0 0" axis="0 0 1" range="-1.336 0.207"/>
        <geom size="0.012 0.0614265" pos="0.0614265 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
        <body name="R3_femur" pos="0.122853 0 0">
          <joint name="R3_CF" pos="0 0 0" axis="0 -1 0" range="-1.606 0.035"/>
          <geom size="0.012 0.0700504" pos="0.0700504 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
          <body name="R3_tibia" pos="0.140101 0 0">
            <joint name="R3_FT" pos="0 0 0" axis="0 -1 0" range="-1.606 1.606"/>
            <geom size="0.0096 0.0839697" pos="0.0839697 0 0" quat="0.707107 0 -0.707107 0" type="capsule" mass="0.1"/>
            <geom name="R3_foot" size="0.018" pos="0.167939 0 0" mass="0.005" material="foot"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="L1_BC" joint="L1_BC" ctrlrange="-0.35 1.556"/>
    <general name="L1_CF" joint="L1_CF" ctrlrange="-1.808 -0.549"/>
    <general name="L1_FT" joint="L1_FT" ctrlrange="-1.556 1.556"/>
    <general name="L2_BC" joint="L2_BC" ctrlrange="-0.212 0.371"/>
    <general name="L2_CF" joint="L2_CF" ctrlrange="-1.556 -0.015"/>
    <general name="L2_FT" joint="L2_FT" ctrlrange="-1.556 1.556"/>
    <general name="L3_BC" joint="L3_BC" ctrlrange="-1.286 0.157"/>
    <general name="L3_CF" joint="L3_CF" ctrlrange="-1.556 -0.015"/>
    <general name="L3_FT" joint="L3_FT" ctrlrange="-1.556 1.556"/>
    <general name="R1_BC" joint="R1_BC" ctrlrange="-0.35 1.556"/>
    <general name="R1_CF" joint="R1_CF" ctrlrange="-1.808 -0.549"/>
    <general name="R1_FT" joint="R1_FT" ctrlrange="-1.556 1.556"/>
    <general name="R2_BC" joint="R2_BC" ctrlrange="-0.212 0.371"/>
    <general name="R2_CF" joint="R2_CF" ctrlrange="-1.556 -0.015"/>
    <general name="R2_FT" joint="R2_FT" ctrlrange="-1.556 1.556"/>
    <general name="R3_BC" joint="R3_BC" ctrlrange="-1.286 0.157"/>
    <general name="R3_CF" joint="R3_CF" ctrlrange="-1.556 -0.015"/>
    <general name="R3_FT" joint="R3_FT" ctrlrange="-1.556 1.556"/>
  </actuator>
</mujoco>
