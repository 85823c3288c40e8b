# The sample study: the four simulated scenarios and the real KITTI drive 0005, every ground
# method. Relative paths are taken from this file's folder (a simulated sequence's reference
# from inside its simulated folder). Run from the repository root:
#   bash ../shared/data/unpack.sh build/data     # the KITTI drive, once
#   build/lidar_slam study --manifest data_samples/study.yaml --out study_out
sequences:
  - name: demo
    simulate: scenarios/demo.yaml        # simulated into OUT/sim/demo first
    config: ../configs/vlp16.yaml
  - name: campus_slopes
    simulate: scenarios/campus_slopes.yaml
    config: ../configs/vlp16.yaml
    frames: "0:300"
  - name: offroad_atv
    simulate: scenarios/offroad_atv.yaml
    config: ../configs/vlp16.yaml
    frames: "0:300"
  - name: indoor_corridor
    simulate: scenarios/indoor_corridor.yaml
    config: ../configs/vlp16.yaml
    frames: "0:300"
  - name: kitti_0005
    input: ../build/data/kitti_2011_09_26_drive_0005
    config: ../configs/hdl64e_kitti.yaml
    reference:
      gps: ../build/data/kitti_2011_09_26_drive_0005/oxts
      kind: ins
methods: [lego, refined, gpf]
