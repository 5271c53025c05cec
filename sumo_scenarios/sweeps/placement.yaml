# Paper Section 6.3.3 (Fig. 13): 10 % CAVs (5 of 50) placed front / middle / rear /
# uniformly, and at random for reference; AdapKoopPC, full communication.
name: placement
base: ../large.yaml
set: {outputs.fcd: false, outputs.plots: false, controller.type: adapkooppc, vehicles.penetration: 0.1, controller.params.preset: paper}
grid:
  vehicles.placement: [front, middle, rear, uniform, random]
  seed: [1, 2, 3]
