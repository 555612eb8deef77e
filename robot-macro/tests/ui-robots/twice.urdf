<robot name="twice">
  <link name="base"/>
  <link name="base"/>
</robot>
