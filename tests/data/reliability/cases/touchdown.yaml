# The UM bogie with the run stopped when a contact point touches down
# (scenario stop_on_touchdown); with Ul_v = -500 the magnets push the frame
# onto its skids (status contact_touchdown)
extends: ../../../../models/um/bogie_6dof.yaml
scenario: {stop_on_touchdown: true}
