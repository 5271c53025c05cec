# Paper Section 6.3: 50 vehicles behind the head, 20 % trucks, 10 % CAVs (random
# placement, the first vehicle behind the head a CAV). Sweep penetration with
#   --set vehicles.penetration=0.2   and placement with --set vehicles.placement=front
name: large
seed: 7
dt: 0.12
duration: 180
initial_speed: 25
vehicles:
  count: 50
  truck_share: 0.2
  penetration: 0.1
  placement: random
head: {type: sinusoid, v0: 25, amplitude: 5, omega: 0.1667, t_start: 4.8}
controller: {type: none}
