# CAD files as meshes (core/scene/step_reader.h): each refused naming the STEP file and what
# is wrong. Exec'd by make_cases.py with its names (mesh_case, case, edit, ...) in scope.

_HOLLOW_STEP = ("ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n"
                "FILE_NAME('','',(''),(''),'','','');\nFILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\n"
                "DATA;\nENDSEC;\nEND-ISO-10303-21;\n")
mesh_case("step_not_step", "an STL's text in a file named .step", "part.step",
          "solid cube\nendsolid cube\n",
          '{dir}/part.step: not a STEP file: a STEP file (ISO 10303-21) begins with "ISO-10303-21;"')
mesh_case("step_no_product", "a STEP file whose data section is empty", "hollow.step", _HOLLOW_STEP,
          "{dir}/hollow.step: the STEP file holds no product to transfer")
mesh_case("step_cut_in_its_header", "a STEP file cut off inside its header", "cut.stp",
          _HOLLOW_STEP[:60], "{dir}/cut.stp: ")
