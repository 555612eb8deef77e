<robot name="odd names">
  <link name="base link"/>
  <joint name="fn" type="revolute">
    <parent link="base link"/><child link="self"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/>
  </joint>
  <link name="self">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="*/ fn evil() {} /* &quot;x&quot;" type="revolute">
    <parent link="self"/><child link="a-b.c"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/>
  </joint>
  <link name="a-b.c">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="gripper joint" type="prismatic">
    <parent link="a-b.c"/><child link="finger"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0.01" upper="0.04" effort="10" velocity="0.2"/>
  </joint>
  <link name="finger">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
</robot>
