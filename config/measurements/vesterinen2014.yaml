# Sidecar of vesterinen2014.csv (docs/modelling/measurements.md).
description: >-
  Vesterinen, Saira, Bruno, DiCarlo 2014: the training data of the inference stage, read off
  Figs. 2, S2, S3, Table S3 and the main text (values and uncertainties as config/README.md argues)
populations: measured
device: config/devices/vesterinen2014.yaml
