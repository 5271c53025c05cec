# Paper Section 6.2: small mixed system, 10 vehicles behind the head:
# 2 CAVs, 2 trucks, 6 cars, fixed arrangement, the first vehicle behind the head a CAV.
# (Paper Figs. 9-10: HDV8 and HDV10 are trucks.)
name: small
seed: 7
dt: 0.12
duration: 180
initial_speed: 25
vehicles:
  order:
    - {role: cav, type: car}    # 1
    - {role: hdv, type: car}    # 2
    - {role: hdv, type: car}    # 3
    - {role: hdv, type: car}    # 4
    - {role: hdv, type: car}    # 5
    - {role: cav, type: car}    # 6
    - {role: hdv, type: car}    # 7
    - {role: hdv, type: truck}  # 8
    - {role: hdv, type: car}    # 9
    - {role: hdv, type: truck}  # 10
head: {type: sinusoid, v0: 25, amplitude: 5, omega: 0.1667, t_start: 4.8}
controller: {type: none}
