# reliability trial (../../../shared/reports/reliability-trial.md) case include_repeat_bomb: include repeat 1000 x include repeat 1000 x 1000 bodies
include:
  - {file: inc/mid.yaml, prefix: "t{i}.", repeat: {count: 1000, index: i}}
scenario: {duration: 1}
