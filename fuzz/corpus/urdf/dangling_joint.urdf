<robot name="x"><link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="missing"/></joint></robot>
