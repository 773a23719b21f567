%YAML:1.0
---
opencv_ml_rtrees:
   format: 3
   is_classifier: 1
   var_all: 11
   var_count: 10
   ord_var_count: 10
   cat_var_count: 1
   training_params:
      use_surrogates: 0
      max_categories: 10
      regression_accuracy: 0.
      max_depth: 10
      min_sample_count: 4
      cross_validation_folds: 0
      priors: !!opencv-matrix
         rows: 1
         cols: 4
         dt: f
         data: [ 3.04697990e+00, 3.28985500e+00, 4.51741314e+00,
             6.82706785e+00 ]
      nactive_vars: 0
   global_var_idx: 1
   var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 ]
   var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 ]
   cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
   class_labels: [ 0, 1, 2, 3 ]
   missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
   oob_error: 0.
   ntrees: 60
   trees:
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.6090175781250000e+03,
                      le:4.0727783203125000e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0433822021484375e+03,
                      le:1.4023905944824219e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.5190113830566406e+02,
                      le:4.6358135986328125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2661096954345703e+02,
                      le:6.6834240722656250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0799384307861328e+02,
                      le:8.2304582595825195e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2084838867187500e+02,
                      le:7.0116510009765625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.8160301208496094e+01,
                      le:-4.5999984741210938e+00 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5356582031250000e+03,
                      le:3.6899307250976562e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5787658691406250e+03,
                      le:2.1286119079589844e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1025548095703125e+03,
                      le:5.0791065216064453e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.7720446777343750e+02,
                      le:2.2016502380371094e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.5272039794921875e+02,
                      le:1.5744375610351562e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1865710449218750e+03,
                      le:4.2420196533203125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8449907226562500e+03,
                      le:4.7710281372070312e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.9209195556640625e+03,
                      le:2.4214591979980469e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.2742434692382812e+02,
                      le:4.7623260498046875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.7091204833984375e+02,
                      le:2.6612103271484375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.0786126708984375e+02,
                      le:6.2245654296875000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.3260668945312500e+02,
                      le:4.6709710693359375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.0431283950805664e+01,
                      le:5.4517239332199097e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.6287235260009766e+01,
                      le:4.0558245778083801e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2061967849731445e+01,
                      le:2.7166754150390625e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.3810278320312500e+02,
                      le:5.5411291503906250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.3522424316406250e+02,
                      le:-1.5896874427795410e+01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.8904392242431641e+01,
                      le:2.9952046275138855e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.9921096801757812e+01,
                      le:9.4281013488769531e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.4982994079589844e+01,
                      le:9.8225244140625000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.7182319641113281e+01,
                      le:9.4242966175079346e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.7409591674804688e+01,
                      le:7.1115637207031250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.0666110992431641e+01,
                      le:4.8118383789062500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.0394332885742188e+01,
                      le:2.9084649658203125e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.2655673980712891e+01,
                      le:7.9801141357421875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.6727285156250000e+03,
                      le:8.1947418212890625e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0994053955078125e+03,
                      le:6.0127954101562500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0430751953125000e+03,
                      le:3.1228155517578125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0979891204833984e+02,
                      le:6.7095489501953125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.9543998718261719e+01,
                      le:2.5701594352722168e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.2527282714843750e+01,
                      le:4.6341558837890625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0556834411621094e+02,
                      le:5.0275001525878906e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.0713050842285156e+01,
                      le:8.3729431152343750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3277104492187500e+03,
                      le:1.2594788360595703e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6489611816406250e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8094389648437500e+03,
                      le:1.9696029663085938e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1026504516601562e+02,
                      le:2.1499786376953125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3479252929687500e+03,
                      le:4.2050039672851562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7652020263671875e+03,
                      le:2.4008966064453125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7307830810546875e+03,
                      le:4.0625704956054688e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.5127045898437500e+03,
                      le:5.9804467773437500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.8372573852539062e+01,
                      le:6.1871191406250000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.2147912597656250e+02,
                      le:5.0970880126953125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.6701306152343750e+02,
                      le:3.9686737060546875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.6035296630859375e+02,
                      le:4.0411999511718750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.3668959045410156e+02,
                      le:3.3343997192382812e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.2160455322265625e+02,
                      le:4.9432592773437500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.2112677001953125e+02,
                      le:5.3545483398437500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.7575622558593750e+02,
                      le:6.1571142578125000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.5173187255859375e+01,
                      le:4.6090490722656250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.4269725799560547e+01,
                      le:6.7541833496093750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.4356559753417969e+01,
                      le:9.2934525012969971e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.1174694061279297e+01,
                      le:6.8529016113281250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.1229072570800781e+01,
                      le:8.6608624267578125e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.9722160339355469e+01,
                      le:5.4784692382812500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.5047256469726562e+01,
                      le:6.6157885742187500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.9518493652343750e+01,
                      le:6.9161669921875000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:7.4435981750488281e+01,
                      le:5.8236068487167358e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.1790981292724609e+01,
                      le:1.0762258911132812e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.3846466064453125e+01,
                      le:5.1649346923828125e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.8904392242431641e+01,
                      le:5.8612451171875000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.6884636230468750e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0139628295898438e+03,
                      le:1.2559968566894531e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.3985590820312500e+03,
                      le:2.0914970397949219e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.1155153808593750e+03,
                      le:3.6966912841796875e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0635953369140625e+03,
                      le:4.0621740722656250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.4518237304687500e+02,
                      le:1.1741241455078125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.9686410522460938e+02,
                      le:2.6587500000000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8342747802734375e+03,
                      le:5.7815185546875000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8004957275390625e+03,
                      le:1.8229702758789062e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7476909179687500e+03,
                      le:6.6062500000000000e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4943162841796875e+03,
                      le:4.4719793701171875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5013978271484375e+03,
                      le:-2.3457811355590820e+01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.4602335205078125e+03,
                      le:4.1238623046875000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.1444854736328125e+01,
                      le:4.6762365102767944e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0912815093994141e+02,
                      le:6.8126049804687500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.7808784484863281e+01,
                      le:8.9311051368713379e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.7277099609375000e+01,
                      le:4.8591448974609375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.6649238586425781e+01,
                      le:-7.9062509536743164e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.4310125732421875e+02,
                      le:4.6786154174804688e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0073913574218750e+02,
                      le:6.9383691406250000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.1308441162109375e+02,
                      le:3.2506814575195312e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.8558453369140625e+02,
                      le:7.1535937500000000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3430009460449219e+02,
                      le:3.6283154296875000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3309521484375000e+02,
                      le:4.6301448345184326e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3125799560546875e+02,
                      le:7.0268103027343750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.9489532470703125e+01,
                      le:9.3494274902343750e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.0355251312255859e+01,
                      le:-9.2026565551757812e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.7269580841064453e+01,
                      le:-1.0300468444824219e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.6110849609375000e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.3757708740234375e+02,
                      le:1.6070486450195312e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.4126106262207031e+01,
                      le:6.6423684358596802e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.8769750976562500e+03,
                      le:1.8525640869140625e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2153791503906250e+03,
                      le:2.3055499267578125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1760832519531250e+03,
                      le:4.6480749511718750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.5287227783203125e+03,
                      le:2.0918849182128906e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.3163349609375000e+03,
                      le:4.3667962646484375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.3993780517578125e+02,
                      le:5.2868054199218750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.2047015380859375e+02,
                      le:4.6709710693359375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.5016168212890625e+02,
                      le:4.4719793701171875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9.2816741943359375e+01,
                      le:3.3952029418945312e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2347459411621094e+02,
                      le:9.7180984914302826e-02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.9217884063720703e+01,
                      le:9.2693442106246948e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.8323345947265625e+02,
                      le:5.7039294433593750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.6398779296875000e+02,
                      le:7.2297326660156250e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.2880062103271484e+01,
                      le:7.0568957519531250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.6206399917602539e+01,
                      le:4.9451849365234375e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.5930473327636719e+02,
                      le:8.6048555374145508e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6.4038406372070312e+01,
                      le:4.3396835327148438e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1045479583740234e+02,
                      le:2.8730917358398438e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0923574829101562e+02,
                      le:3.9754520416259766e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2231000518798828e+02,
                      le:4.6301448345184326e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4428463134765625e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4440380859375000e+03,
                      le:1.1249127388000488e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5067175292968750e+03,
                      le:4.1915246582031250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4988629150390625e+03,
                      le:2.8374688720703125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4638629150390625e+03,
                      le:1.8673880004882812e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.2788093566894531e+01,
                      le:3.6432659912109375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.3438724517822266e+01,
                      le:6.9063234329223633e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.2286991119384766e+01,
                      le:3.0514373779296875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.1106212615966797e+01,
                      le:8.0628687143325806e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.3661621093750000e+01,
                      le:3.9858581542968750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9014987945556641e+01,
                      le:2.0205076599121094e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.9429161071777344e+01,
                      le:2.0597811889648438e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.1671708984375000e+03,
                      le:1.8323748779296875e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6033491210937500e+03,
                      le:3.7028070068359375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.2915527343750000e+03,
                      le:3.0342498779296875e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.9202032470703125e+02,
                      le:3.3464715576171875e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1528786621093750e+03,
                      le:4.2703125000000000e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.2025054931640625e+02,
                      le:4.8328219604492188e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.1519396972656250e+02,
                      le:4.5660162353515625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.6962905883789062e+01,
                      le:2.0091943359375000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.0066235351562500e+02,
                      le:2.8622985839843750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.1126528930664062e+02,
                      le:5.7772070312500000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.9641650390625000e+02,
                      le:6.3138946533203125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3760433959960938e+02,
                      le:4.5435034179687500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5723117065429688e+02,
                      le:5.6664800643920898e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.3595268249511719e+01,
                      le:1.8677963256835938e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.1620666503906250e+01,
                      le:6.5560144042968750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.0231849670410156e+01,
                      le:4.3256210327148438e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.9504619598388672e+01,
                      le:7.4414428710937500e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.3056865692138672e+01,
                      le:4.4430856323242188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6917391357421875e+03,
                      le:2.1860284959984710e-06 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0297908782958984e+02,
                      le:7.3500000000000000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.7396058349609375e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6947532958984375e+03,
                      le:3.9306781005859375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4538908386230469e+02,
                      le:1.8898199462890625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:8.8044075012207031e+01,
                      le:2.7198062133789062e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5968508300781250e+03,
                      le:4.2335705566406250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.9646200180053711e+01,
                      le:5.2159967041015625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.0739911651611328e+02,
                      le:8.6608624267578125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:9.4208976745605469e+01,
                      le:9.1086143255233765e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.6124252319335938e+01,
                      le:6.9442184448242188e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.3684188842773438e+01,
                      le:2.6590966796875000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4732873535156250e+03,
                      le:2.2976773071289062e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.0236553955078125e+02,
                      le:5.2829168701171875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3159175109863281e+02,
                      le:4.5902301025390625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.0271842956542969e+01,
                      le:2.7206762695312500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.9143959045410156e+01,
                      le:3.3235443115234375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.2754211425781250e+01,
                      le:2.0247500610351562e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.7289497070312500e+03,
                      le:4.0727775573730469e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1034998779296875e+03,
                      le:5.0000002374872565e-04 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3911283874511719e+02,
                      le:4.0356280517578125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2663031768798828e+02,
                      le:4.5349353027343750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.5686706542968750e+01,
                      le:7.0000076293945312e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1612193298339844e+02,
                      le:4.6617291259765625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.6981330871582031e+01,
                      le:8.5296252441406250e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.3476770019531250e+02,
                      le:1.3727030944824219e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8524753570556641e+01,
                      le:6.9015625000000000e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5302722167968750e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.2474384765625000e+03,
                      le:3.4234375000000000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1805880126953125e+03,
                      le:3.1866949462890625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3125363769531250e+03,
                      le:4.3667962646484375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8498883056640625e+03,
                      le:4.7859783935546875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7697138671875000e+03,
                      le:3.2676300048828125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6898416748046875e+03,
                      le:1.8285673522949219e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.4310852050781250e+01,
                      le:5.6863802671432495e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6570592041015625e+03,
                      le:3.0596520996093750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.3094891357421875e+02,
                      le:2.8257031250000000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1986429595947266e+02,
                      le:4.0621044921875000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.7699981689453125e+02,
                      le:-2.2375001907348633e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5388125610351562e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4064587402343750e+02,
                      le:6.8965173339843750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.5590213775634766e+01,
                      le:1.4778575134277344e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.3276127624511719e+02,
                      le:3.1182397460937500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.6339324951171875e+01,
                      le:-1.2735937118530273e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.5606220245361328e+01,
                      le:8.3078753948211670e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1571735382080078e+01,
                      le:6.5834484863281250e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.4577685546875000e+02,
                      le:2.0123350524902344e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.4983630371093750e+02,
                      le:4.7572442626953125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.2934284210205078e+01,
                      le:6.5412756347656250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.2799293518066406e+01,
                      le:8.2089065551757812e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.7880569458007812e+01,
                      le:8.1903660297393799e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.2166589355468750e+02,
                      le:3.0809692382812500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.7808784484863281e+01,
                      le:9.3220306396484375e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3970288085937500e+02,
                      le:4.7409567260742188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5882524414062500e+03,
                      le:1.0993896484375000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3567436523437500e+03,
                      le:2.0397463989257812e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0226060791015625e+03,
                      le:1.2770784759521484e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.3142166137695312e+01,
                      le:4.4290626525878906e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1860297851562500e+03,
                      le:4.6711102294921875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7351701660156250e+03,
                      le:4.2728393554687500e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.0009417724609375e+02,
                      le:4.5349353027343750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.5228022460937500e+03,
                      le:1.4095938110351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1750761718750000e+03,
                      le:2.5272303771972656e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1643404541015625e+03,
                      le:4.2693942260742188e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.5008428955078125e+02,
                      le:2.7202575683593750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.0188131713867188e+02,
                      le:1.0935311889648438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.5189288330078125e+02,
                      le:2.1664762878417969e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.0620872497558594e+01,
                      le:3.6883367919921875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.2001197814941406e+01,
                      le:5.5605530738830566e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.5454446411132812e+02,
                      le:4.4464709472656250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.4663159179687500e+02,
                      le:2.7286779785156250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.9489448547363281e+01,
                      le:1.6911545395851135e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.9752313613891602e+01,
                      le:4.2765783691406250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5671132812500000e+03,
                      le:3.5620672607421875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.1927828369140625e+03,
                      le:4.0878192138671875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.2647399902343750e+02,
                      le:3.5858093261718750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.8893253326416016e+01,
                      le:3.7190344238281250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0175596923828125e+03,
                      le:-3.3018749237060547e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.9445411682128906e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.9119921875000000e+02,
                      le:4.6513659667968750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.9137506103515625e+02,
                      le:3.1182397460937500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.9806872558593750e+02,
                      le:5.2525318145751953e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.0712673187255859e+01,
                      le:7.6765143871307373e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.8117669677734375e+02,
                      le:5.0027947998046875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.8059777832031250e+02,
                      le:5.7039294433593750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.7678348541259766e+01,
                      le:4.9126898193359375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.2137253417968750e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3783789062500000e+03,
                      le:1.4016973876953125e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.8429428710937500e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3198146972656250e+03,
                      le:4.3667962646484375e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6738923339843750e+03,
                      le:4.0532720947265625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.4715396118164062e+02,
                      le:3.6554382324218750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.0585800170898438e+01,
                      le:4.8753063964843750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.1273596191406250e+02,
                      le:4.9458728027343750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.2937359619140625e+02,
                      le:5.8520422363281250e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.1899237060546875e+02,
                      le:2.5679934769868851e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.9156471252441406e+01,
                      le:4.6210687255859375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.8511177062988281e+01,
                      le:4.5624298095703125e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.9707629394531250e+02,
                      le:6.1600018310546875e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.0831169128417969e+01,
                      le:4.6031307983398438e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.2110870361328125e+01,
                      le:8.6021316051483154e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.4782829284667969e+01,
                      le:6.8059307861328125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.6555419921875000e+02,
                      le:9.4998383522033691e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0261154937744141e+02,
                      le:7.2451666259765625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.8009866714477539e+01,
                      le:4.1209478759765625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:9.6279800415039062e+01,
                      le:2.7359768676757812e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.3378997802734375e+01,
                      le:4.2824518680572510e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.8142967224121094e+01,
                      le:-6.2620315551757812e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0167291259765625e+02,
                      le:7.0268103027343750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6076821289062500e+03,
                      le:3.3343997192382812e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5966475830078125e+03,
                      le:2.5722100830078125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5756080322265625e+03,
                      le:1.3255088329315186e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5729729003906250e+03,
                      le:1.8673880004882812e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.3269294738769531e+01,
                      le:3.6432659912109375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1165451812744141e+02,
                      le:2.4033753967285156e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1458364105224609e+02,
                      le:3.3127420043945312e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.7705650329589844e+01,
                      le:3.4066561889648438e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.0323410034179688e+01,
                      le:5.7712426757812500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.1267858886718750e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6247692871093750e+03,
                      le:3.6868130493164062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5475482177734375e+03,
                      le:3.5629746913909912e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.1255356445312500e+03,
                      le:4.3956694602966309e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.5506146240234375e+02,
                      le:1.6704231262207031e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.2712969970703125e+02,
                      le:6.2147106170654297e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.8775140380859375e+02,
                      le:2.9902276611328125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.9645898437500000e+02,
                      le:2.3459136962890625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2831357421875000e+03,
                      le:4.3667962646484375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7061523437500000e+03,
                      le:4.2050039672851562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.7004465332031250e+03,
                      le:3.8929705810546875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.2985289001464844e+02,
                      le:3.4066021728515625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.4774986267089844e+01,
                      le:5.1273559570312500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.8573248291015625e+02,
                      le:7.0609378814697266e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.0211366271972656e+02,
                      le:1.9635134887695312e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5674732971191406e+02,
                      le:6.6834240722656250e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5486140441894531e+02,
                      le:9.5906054687500000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.6816696166992188e+01,
                      le:8.1000756835937500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.7068023681640625e+01,
                      le:4.6301448345184326e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.2642852783203125e+01,
                      le:-1.0297656250000000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2583205413818359e+02,
                      le:-3.3018749237060547e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.1104087829589844e+01,
                      le:2.8712719726562500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:6.9269439697265625e+01,
                      le:9.8495072126388550e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.4364639282226562e+01,
                      le:5.0948321819305420e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.9369491577148438e+01,
                      le:4.4098388671875000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.7991348266601562e+01,
                      le:2.3970541381835938e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.8737451171875000e+02,
                      le:6.3225158691406250e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.3352401733398438e+01,
                      le:4.7183337402343750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.0430798339843750e+02,
                      le:5.3461218261718750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.5271734619140625e+02,
                      le:7.6111351013183594e+01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.5730603027343750e+02,
                      le:1.0469726562500000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.0890884399414062e+01,
                      le:1.9580813598632812e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.9235385894775391e+01,
                      le:9.6081912517547607e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.4881130218505859e+01,
                      le:1.0092312622070312e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.6744445800781250e+01,
                      le:7.0579498291015625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.9693061828613281e+01,
                      le:8.8201451301574707e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5654714355468750e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5365169677734375e+03,
                      le:2.0915289306640625e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5274775390625000e+03,
                      le:2.8521899414062500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4366126708984375e+03,
                      le:1.8589808654785156e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.5961021423339844e+01,
                      le:4.0864865112304688e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3682127380371094e+02,
                      le:4.3307641601562500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0697529602050781e+02,
                      le:3.0724243164062500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.2442096710205078e+01,
                      le:6.3981848955154419e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.9788600921630859e+01,
                      le:2.5979318237304688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6719499511718750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3305778808593750e+03,
                      le:1.0993754577636719e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.1309255371093750e+03,
                      le:8.1947235107421875e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0802152099609375e+03,
                      le:1.4024546813964844e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3314056396484375e+02,
                      le:7.5987152099609375e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3332398986816406e+02,
                      le:6.7095489501953125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.3856140136718750e+01,
                      le:4.6358135986328125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0369702911376953e+02,
                      le:8.3538354492187500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.0876262664794922e+01,
                      le:6.9837265014648438e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1629782714843750e+03,
                      le:4.1063470458984375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.9567441406250000e+03,
                      le:3.5193283081054688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.5476016235351562e+02,
                      le:3.1090557861328125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3324666748046875e+03,
                      le:3.4764060974121094e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.6037420654296875e+02,
                      le:-9.5921878814697266e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.3046983337402344e+02,
                      le:8.5877645015716553e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.1776912689208984e+01,
                      le:6.6197277832031250e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1534009552001953e+02,
                      le:6.7489941406250000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1882186126708984e+02,
                      le:4.6881979703903198e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.0756470489501953e+02,
                      le:2.4474342167377472e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.2061967849731445e+01,
                      le:6.2726763916015625e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.9174682617187500e+02,
                      le:5.5651391601562500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.7967608642578125e+02,
                      le:1.0755979919433594e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.2578561401367188e+02,
                      le:4.5582324218750000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.0411706542968750e+02,
                      le:2.1312229919433594e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.0073480224609375e+02,
                      le:4.6815612792968750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.1791729736328125e+02,
                      le:4.6121362304687500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.1548413085937500e+02,
                      le:4.4957220458984375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1116632461547852e+01,
                      le:4.5228845214843750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:9.4639785766601562e+01,
                      le:2.3746438324451447e-02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.9736167907714844e+01,
                      le:4.8823538208007812e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.8513084411621094e+01,
                      le:5.8644439697265625e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.8819734191894531e+02,
                      le:3.8773413085937500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.8202117919921875e+02,
                      le:2.9768447875976562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4896720886230469e+01,
                      le:3.0809033203125000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.6063242187500000e+03,
                      le:1.0777555847167969e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.3682978515625000e+03,
                      le:4.0727775573730469e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.2190753173828125e+02,
                      le:6.0102935791015625e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.4019464111328125e+02,
                      le:6.9063209533691406e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.0382548522949219e+02,
                      le:3.4525230407714844e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.0440455627441406e+02,
                      le:2.2643475341796875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.9977394104003906e+01,
                      le:3.3205087280273438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1212605285644531e+02,
                      le:4.5585021972656250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.4504669189453125e+01,
                      le:7.0531250000000000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.2831115722656250e+01,
                      le:6.5308776855468750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.7062179565429688e+01,
                      le:-1.0300468444824219e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2302165527343750e+03,
                      le:7.4221351623535156e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8370927734375000e+03,
                      le:4.1366668701171875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.7142888183593750e+03,
                      le:3.6911859130859375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.4164919433593750e+03,
                      le:1.9130178833007812e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.3446710205078125e+02,
                      le:3.6167510986328125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.6049685668945312e+02,
                      le:4.1655911254882812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4116223144531250e+02,
                      le:6.1098438262939453e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.7867309570312500e+01,
                      le:5.0896200561523438e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.9165039062500000e+02,
                      le:4.8215655517578125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.5875213623046875e+02,
                      le:2.9084649658203125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.7752868652343750e+02,
                      le:6.5211108398437500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.2266410827636719e+01,
                      le:4.5579251098632812e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0762714385986328e+02,
                      le:7.0508215332031250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.7158332824707031e+01,
                      le:5.4400122165679932e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.0355693817138672e+01,
                      le:4.5615771484375000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.2844669342041016e+01,
                      le:7.4626427888870239e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0723915863037109e+02,
                      le:2.8730917358398438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.0635195922851562e+02,
                      le:5.1569175720214844e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.6573631286621094e+01,
                      le:6.6514868164062500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.9370239257812500e+01,
                      le:-9.4960937500000000e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.5110808105468750e+03,
                      le:2.0439175415039062e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4293394775390625e+03,
                      le:4.2213195800781250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5494409179687500e+03,
                      le:3.8063128662109375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.9174751281738281e+02,
                      le:1.9977276611328125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4023323974609375e+03,
                      le:1.3538333129882812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.0271286010742188e+02,
                      le:2.7198461914062500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6303445434570312e+02,
                      le:2.4478666687011719e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.2638493347167969e+02,
                      le:1.8158602905273438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.0103195190429688e+02,
                      le:4.3334289550781250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.3239593505859375e+01,
                      le:4.7201107788085938e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.0115997314453125e+01,
                      le:5.1631616210937500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.3448190917968750e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.2802307128906250e+03,
                      le:1.4298016357421875e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2634260253906250e+03,
                      le:7.4249359130859375e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8059768066406250e+03,
                      le:4.1407250976562500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.3028549804687500e+03,
                      le:1.2738257598876953e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.7471520996093750e+02,
                      le:2.2418914794921875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.2384973144531250e+02,
                      le:4.1900001525878906e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.9082742309570312e+02,
                      le:2.6075610351562500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.1741699218750000e+02,
                      le:7.3321455717086792e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.4566777038574219e+02,
                      le:1.4155113220214844e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.9752313613891602e+01,
                      le:2.2775765991210938e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.4375791931152344e+02,
                      le:3.1045770263671875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5612823486328125e+02,
                      le:2.4397381591796875e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1222745895385742e+01,
                      le:2.8772857666015625e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5218559265136719e+02,
                      le:4.2047485351562500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1116171264648438e+02,
                      le:2.2750997924804688e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0114595336914062e+03,
                      le:6.5138085937500000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.2071197509765625e+02,
                      le:6.0966326904296875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.3160934448242188e+01,
                      le:4.5776760864257812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.4197494506835938e+02,
                      le:6.8126049804687500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:6.6815147399902344e+01,
                      le:4.6835229492187500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.6445537567138672e+01,
                      le:7.8196549415588379e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.4971729278564453e+01,
                      le:9.9226951599121094e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.6954099655151367e+01,
                      le:1.8070579528808594e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.2929577636718750e+02,
                      le:5.4400122165679932e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4109794616699219e+02,
                      le:6.5295111083984375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4312106323242188e+02,
                      le:4.4520834350585938e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.1742624664306641e+02,
                      le:4.1974380493164062e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.8518859863281250e+01,
                      le:-9.6432815551757812e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.6469490051269531e+01,
                      le:5.1145520019531250e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.2913301467895508e+01,
                      le:4.9921343994140625e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.0966688156127930e+01,
                      le:1.0290570259094238e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.3457102050781250e+03,
                      le:6.8682519531250000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.4298251953125000e+03,
                      le:3.8077062988281250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4751324462890625e+02,
                      le:2.5322558593750000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3266490478515625e+03,
                      le:5.1715692138671875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.7035322265625000e+03,
                      le:1.0520849227905273e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.7850263671875000e+03,
                      le:2.4560472106933594e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7568603515625000e+03,
                      le:2.8374688720703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.7006533203125000e+03,
                      le:6.0407325744628906e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.7674334716796875e+02,
                      le:3.4380823373794556e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1595825958251953e+02,
                      le:2.3881094360351562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.8740478515625000e+01,
                      le:4.3052026367187500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.1801387786865234e+01,
                      le:3.8228457641601562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.4857044219970703e+01,
                      le:1.8019097900390625e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.5728759765625000e+03,
                      le:1.0777697753906250e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4088540039062500e+03,
                      le:2.0397463989257812e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.8975720214843750e+02,
                      le:3.7201849365234375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.8193365478515625e+02,
                      le:3.0237432861328125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.5720649719238281e+01,
                      le:5.8713239431381226e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3833599853515625e+02,
                      le:1.7605496215820312e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.1478571777343750e+03,
                      le:7.4221351623535156e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5527762451171875e+03,
                      le:3.4170310974121094e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.0167004394531250e+02,
                      le:3.1581466674804688e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.9143774414062500e+02,
                      le:4.8084619140625000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7562078857421875e+02,
                      le:4.3857595825195312e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.7316705703735352e+01,
                      le:2.1058079528808594e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.6927124023437500e+02,
                      le:4.5905581665039062e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.8677955627441406e+01,
                      le:4.4987152099609375e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.2655673980712891e+01,
                      le:7.5638520717620850e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.9364027404785156e+02,
                      le:1.1006250381469727e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.9217578125000000e+02,
                      le:9.5906054687500000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3774426269531250e+02,
                      le:4.6568939208984375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.0787223815917969e+01,
                      le:-4.5062500000000000e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.7654113769531250e+01,
                      le:-1.0300468444824219e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3381668701171875e+03,
                      le:2.7923236083984375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1763394775390625e+03,
                      le:3.8252539062500000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.8066535949707031e+01,
                      le:4.5210968017578125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.7220474243164062e+01,
                      le:1.9930099487304688e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6479201660156250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.3723151855468750e+03,
                      le:3.6509231567382812e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3862586669921875e+03,
                      le:4.6968096923828125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.3043535156250000e+03,
                      le:4.4211553955078125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8679048156738281e+02,
                      le:5.0968994140625000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.5195330810546875e+02,
                      le:5.3338342285156250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.4717063903808594e+02,
                      le:3.9944378662109375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.9153915405273438e+01,
                      le:2.8212811279296875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.5108947753906250e+01,
                      le:7.3036909103393555e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3093859863281250e+02,
                      le:3.1550311279296875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.0836456298828125e+01,
                      le:4.4456158447265625e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.8688049316406250e+02,
                      le:1.9679234313964844e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6576674804687500e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4399785156250000e+03,
                      le:1.3418036699295044e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2326280517578125e+03,
                      le:6.9465415954589844e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1132690429687500e+03,
                      le:5.9953619384765625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2939790344238281e+02,
                      le:2.9649999618530273e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1274732208251953e+02,
                      le:-2.1899999618530273e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.4351318359375000e+01,
                      le:1.4694912719726562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.8444145202636719e+01,
                      le:-7.6454681396484375e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.8314853668212891e+01,
                      le:6.9837265014648438e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.7161949157714844e+01,
                      le:4.7166760253906250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.8000646972656250e+02,
                      le:1.2575675964355469e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1011065673828125e+02,
                      le:-1.1240520477294922e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.4070686340332031e+01,
                      le:4.3911425781250000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.5893310546875000e+01,
                      le:3.3734783935546875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.3643760681152344e+01,
                      le:8.8050812482833862e-02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.0113215332031250e+03,
                      le:7.8237991333007812e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9880286865234375e+03,
                      le:1.5556617736816406e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.0896276855468750e+03,
                      le:4.4370062255859375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5403162841796875e+03,
                      le:4.9014416503906250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1212847137451172e+02,
                      le:4.4417114257812500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.6806632995605469e+01,
                      le:1.7708203125000000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.1765966796875000e+02,
                      le:4.9069976806640625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.9002258300781250e+02,
                      le:5.8520422363281250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.8247161865234375e+02,
                      le:4.8171862792968750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.7763336181640625e+02,
                      le:6.7568359375000000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.5484100341796875e+01,
                      le:1.4198436737060547e+01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:9.3909103393554688e+01,
                      le:5.7772070312500000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.0678260803222656e+01,
                      le:2.0921775817871094e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.3553034782409668e+01,
                      le:7.2947633266448975e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.4801529884338379e+01,
                      le:1.0762258911132812e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.2703063964843750e+01,
                      le:5.1906555175781250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.7962896728515625e+02,
                      le:2.1388766479492188e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.5584869384765625e+02,
                      le:4.7709344482421875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.0372033691406250e+02,
                      le:3.5589859008789062e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.9088996887207031e+01,
                      le:2.3358706665039062e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.7057080078125000e+02,
                      le:6.6991035461425781e+01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.8029119873046875e+02,
                      le:1.4863499999046326e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.3595275878906250e+01,
                      le:4.5243017578125000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.8728173828125000e+02,
                      le:3.3343997192382812e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.5289062500000000e+02,
                      le:2.6656008911132812e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.9279663085937500e+01,
                      le:4.1063470458984375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3530422973632812e+02,
                      le:2.3561389160156250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.6595822753906250e+03,
                      le:4.0564720153808594e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0213389892578125e+03,
                      le:1.5895372489467263e-03 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1661456298828125e+02,
                      le:5.9298480224609375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3617553710937500e+02,
                      le:4.8084619140625000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3007901000976562e+02,
                      le:4.7913665771484375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.2288322448730469e+01,
                      le:6.4710534667968750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.7348858642578125e+02,
                      le:4.1691046142578125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.8364660644531250e+02,
                      le:3.1347573852539062e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.0751848220825195e+01,
                      le:5.2907440185546875e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.0733261718750000e+03,
                      le:4.3877532958984375e+01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0812901611328125e+03,
                      le:5.4451672363281250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.0225402221679688e+03,
                      le:3.5816035270690918e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.6941284179687500e+02,
                      le:1.9884397888183594e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.4835821533203125e+02,
                      le:1.9163946533203125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.2669124603271484e+01,
                      le:2.4147184193134308e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.9174011230468750e+02,
                      le:5.7427441406250000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.7253074951171875e+03,
                      le:1.2413080596923828e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6339404296875000e+03,
                      le:2.1401582336425781e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.9658538818359375e+03,
                      le:3.6867333984375000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.9599046630859375e+03,
                      le:4.3658554077148438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6564367675781250e+03,
                      le:3.9361322021484375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.3113085937500000e+02,
                      le:3.4043524169921875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.5708551025390625e+02,
                      le:5.3643334960937500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.3516738891601562e+02,
                      le:6.1189013671875000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.6275497436523438e+01,
                      le:4.5521252441406250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.1175918579101562e+01,
                      le:2.9084649658203125e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1225199127197266e+02,
                      le:4.6301448345184326e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.4927993774414062e+01,
                      le:1.5085588073730469e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.7104202270507812e+01,
                      le:7.4596569824218750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9369979858398438e+01,
                      le:-8.5159378051757812e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.8428921508789062e+02,
                      le:2.8422155761718750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.7168325805664062e+02,
                      le:2.6872186279296875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.2071496582031250e+02,
                      le:3.3544958496093750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.1680822753906250e+02,
                      le:2.4050982666015625e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.3651371002197266e+01,
                      le:2.5686151123046875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2543019104003906e+02,
                      le:4.2700531005859375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.6116411132812500e+03,
                      le:1.0779045104980469e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.8301450195312500e+03,
                      le:1.8443905639648438e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3053605957031250e+03,
                      le:4.3839215087890625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.2198686523437500e+03,
                      le:1.6160974121093750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.9296466064453125e+02,
                      le:3.9043354034423828e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2014601898193359e+02,
                      le:3.1775823235511780e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1094948577880859e+02,
                      le:3.9928247070312500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1312175292968750e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.5479321289062500e+02,
                      le:6.6971847534179688e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7146043701171875e+03,
                      le:5.0935003662109375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6806899414062500e+03,
                      le:6.4943859863281250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.7087628173828125e+02,
                      le:7.2500000000000000e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.9303706359863281e+02,
                      le:8.5462701320648193e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.7355467224121094e+02,
                      le:6.7242596435546875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.5172225952148438e+01,
                      le:1.3914436340332031e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0424602508544922e+02,
                      le:2.1568225860595703e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.9398944854736328e+01,
                      le:-2.9973436355590820e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.9414133071899414e+01,
                      le:7.2959935665130615e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2088271331787109e+02,
                      le:4.8220077514648438e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2110597991943359e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2041608428955078e+02,
                      le:9.7973144531250000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2898118591308594e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.1099011230468750e+02,
                      le:4.6815612792968750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.8529449462890625e+01,
                      le:2.1847653198242188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.9884559631347656e+01,
                      le:4.6191812133789062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.4518928527832031e+01,
                      le:4.5581164550781250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.1291564941406250e+02,
                      le:5.0474731445312500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.9201556396484375e+02,
                      le:4.5905581665039062e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.0394332885742188e+01,
                      le:4.0412783622741699e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3369392089843750e+03,
                      le:3.4983374023437500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.4674377441406250e+02,
                      le:3.0557983398437500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.0884576416015625e+02,
                      le:2.0981518554687500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.7512084960937500e+02,
                      le:4.1699035644531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.7799108886718750e+02,
                      le:5.7292669677734375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.5300079345703125e+01,
                      le:2.1109262084960938e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.9496192932128906e+01,
                      le:4.0318048095703125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.6513825683593750e+03,
                      le:4.0203983306884766e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0811961669921875e+03,
                      le:6.0127954101562500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.9528570556640625e+02,
                      le:3.1228051757812500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5669371032714844e+02,
                      le:4.5585021972656250e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.3100425720214844e+01,
                      le:6.2220739746093750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.6030639648437500e+01,
                      le:7.0531250000000000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.9349868774414062e+01,
                      le:4.6358135986328125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2870622558593750e+03,
                      le:1.6466790771484375e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.8788464355468750e+02,
                      le:1.6180810546875000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2451696777343750e+03,
                      le:4.5269625854492188e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.1517524414062500e+03,
                      le:4.0366104125976562e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.5219788818359375e+03,
                      le:7.5705933570861816e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6796850585937500e+03,
                      le:2.2788745117187500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5490894775390625e+03,
                      le:4.7453771972656250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.4317836914062500e+03,
                      le:4.4417114257812500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5784334716796875e+03,
                      le:4.1559375762939453e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1116171264648438e+02,
                      le:2.4374078369140625e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6211297607421875e+03,
                      le:2.7047882080078125e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.9811584472656250e+01,
                      le:9.8969972133636475e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.8034191131591797e+01,
                      le:3.0257885742187500e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.9691671752929688e+02,
                      le:2.0696965026855469e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.8098977661132812e+02,
                      le:6.3373708724975586e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.4879722595214844e+01,
                      le:3.5549444580078125e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.9014987945556641e+01,
                      le:5.5450618267059326e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.6241203308105469e+01,
                      le:2.5731250000000000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.1177328491210938e+02,
                      le:3.4633581542968750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1751387023925781e+02,
                      le:2.2796966552734375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2018399047851562e+02,
                      le:3.1275637817382812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.7676834106445312e+01,
                      le:1.7421604919433594e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.2426333618164062e+02,
                      le:4.5664691162109375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.6590142822265625e+02,
                      le:6.5235939025878906e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.6007409667968750e+02,
                      le:5.2448962402343750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.8767629623413086e+01,
                      le:7.3338627815246582e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3720504760742188e+02,
                      le:3.0520886230468750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.3501086425781250e+02,
                      le:1.8566642761230469e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.7213568115234375e+02,
                      le:-1.0059374809265137e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.6721015930175781e+01,
                      le:9.9214202880859375e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.9356437683105469e+01,
                      le:5.3841847181320190e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.5767219543457031e+01,
                      le:3.1540930175781250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.3031349182128906e+01,
                      le:6.6621936035156250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.7182319641113281e+01,
                      le:6.6108447265625000e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.3480548095703125e+02,
                      le:6.1960925292968750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.5762779235839844e+01,
                      le:2.9469604492187500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.9288421630859375e+01,
                      le:1.0427169799804688e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.3634067535400391e+01,
                      le:4.6158300781250000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.9986488342285156e+01,
                      le:9.9225354194641113e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.2962413787841797e+01,
                      le:3.3984071016311646e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.5824348449707031e+01,
                      le:4.2948071289062500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.2456630706787109e+01,
                      le:6.9953125000000000e+01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4872927856445312e+02,
                      le:2.9252636718750000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6059404296875000e+03,
                      le:1.7389726257324219e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.4504848632812500e+03,
                      le:1.4920377731323242e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2388955078125000e+03,
                      le:5.5368719482421875e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1072742919921875e+03,
                      le:4.0236517786979675e-02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.0511535644531250e+01,
                      le:5.7071240234375000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.4549140930175781e+01,
                      le:1.7305615234375000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.1814609527587891e+01,
                      le:1.5861100769042969e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.0741305541992188e+02,
                      le:4.2692272949218750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4992926025390625e+02,
                      le:4.5907812500000000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3149972534179688e+02,
                      le:8.0310565185546875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.8130195617675781e+01,
                      le:6.8784259033203125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.7892883300781250e+01,
                      le:6.7064721679687500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.5798530578613281e+01,
                      le:9.1653015136718750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.2868263244628906e+01,
                      le:2.0861267089843750e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9811370849609375e+03,
                      le:2.4633145141601562e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0760706787109375e+03,
                      le:1.1655781555175781e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.5857537841796875e+02,
                      le:4.4104992675781250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8322510986328125e+03,
                      le:4.2600265502929688e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.8530161132812500e+03,
                      le:4.1063470458984375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8848205566406250e+03,
                      le:3.3859350585937500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.8325628662109375e+02,
                      le:4.6440155029296875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.9198492431640625e+02,
                      le:2.7700781250000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.5732421875000000e+02,
                      le:5.6754711914062500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1554448699951172e+02,
                      le:4.9457269287109375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.9237304687500000e+01,
                      le:7.0315466308593750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.2396324157714844e+01,
                      le:5.1741717529296875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.6226863861083984e+01,
                      le:1.0616365051269531e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.6916229248046875e+01,
                      le:4.9267678833007812e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.4656860351562500e+01,
                      le:5.9294976806640625e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.8844078063964844e+01,
                      le:4.8537347412109375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.6804458618164062e+01,
                      le:5.9515270996093750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.3443475341796875e+02,
                      le:6.1035858154296875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1202907562255859e+01,
                      le:6.9573590087890625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.6519558105468750e+03,
                      le:4.0564712524414062e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0761921386718750e+03,
                      le:6.3187377929687500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0780504150390625e+03,
                      le:1.4023905944824219e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.8926315307617188e+01,
                      le:4.5349353027343750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.6433322906494141e+01,
                      le:-1.3074998855590820e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.9720367431640625e+01,
                      le:4.0905380249023438e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0166394042968750e+02,
                      le:5.0900001525878906e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.6391384124755859e+01,
                      le:7.9833312988281250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.3977644042968750e+03,
                      le:1.7592034912109375e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.0327513427734375e+03,
                      le:2.4633145141601562e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.9238531494140625e+02,
                      le:1.1864843750000000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.3348406982421875e+02,
                      le:2.5381997680664062e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9670218505859375e+03,
                      le:3.4701028442382812e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7281746826171875e+03,
                      le:2.1503593444824219e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5761223144531250e+03,
                      le:4.6213830566406250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.2953210449218750e+02,
                      le:2.8374688720703125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.5741177368164062e+02,
                      le:4.0621044921875000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1805236816406250e+02,
                      le:3.2997656250000000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1757305908203125e+02,
                      le:3.3632031250000000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.6575162887573242e+01,
                      le:2.1372715759277344e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.5914043426513672e+01,
                      le:5.6473249197006226e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1936016082763672e+01,
                      le:4.3385659790039062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.7524963378906250e+02,
                      le:1.6281661987304688e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.2201544189453125e+02,
                      le:1.4538809204101562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.6918406677246094e+02,
                      le:6.8128550052642822e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1321109771728516e+02,
                      le:4.4116809964179993e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.0294067382812500e+01,
                      le:1.4290994262695312e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9951828002929688e+01,
                      le:-3.5506546020507812e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.2282363891601562e+01,
                      le:8.3786047363281250e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0898572540283203e+02,
                      le:1.3683312988281250e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.2383081054687500e+02,
                      le:6.5440582275390625e+01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.6909576416015625e+02,
                      le:1.6577883911132812e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.6763684082031250e+02,
                      le:4.8469482421875000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.9369113159179688e+02,
                      le:4.6081640625000000e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.6105155944824219e+01,
                      le:8.0504864501953125e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0226718139648438e+02,
                      le:7.0402514648437500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.1986015319824219e+01,
                      le:2.8019253540039062e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.6222496032714844e+01,
                      le:5.7808691406250000e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.9368145751953125e+02,
                      le:2.0189860534667969e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.0356109619140625e+02,
                      le:4.7756048583984375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.5770587158203125e+02,
                      le:3.2401782226562500e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.4209411621093750e+01,
                      le:4.2340008544921875e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.7090061035156250e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.4135126953125000e+03,
                      le:2.0918849182128906e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.1062709960937500e+03,
                      le:4.0727783203125000e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0103252563476562e+03,
                      le:6.0127954101562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.3187493896484375e+02,
                      le:3.9228637695312500e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.1409399414062500e+02,
                      le:2.0742910766601562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.0229297637939453e+01,
                      le:7.9601768493652344e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1824386596679688e+02,
                      le:4.6358135986328125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.8316909790039062e+01,
                      le:6.4505761718750000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.3977882385253906e+01,
                      le:4.6387069702148438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.8331703186035156e+01,
                      le:7.4414428710937500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7488563232421875e+03,
                      le:7.4221351623535156e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9554328613281250e+03,
                      le:4.6440182495117188e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.3389782714843750e+02,
                      le:5.8082250976562500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5801725769042969e+02,
                      le:-2.5437500476837158e+00 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2600339508056641e+02,
                      le:1.0186058044433594e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2015568542480469e+02,
                      le:8.5403132438659668e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7908569335937500e+01,
                      le:6.6758129882812500e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1085817718505859e+02,
                      le:3.1664025878906250e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.2265586853027344e+01,
                      le:3.0890313720703125e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.1553741455078125e+01,
                      le:3.2342147827148438e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.8140426635742188e+01,
                      le:2.9469604492187500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.2458145141601562e+01,
                      le:6.2306666374206543e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.9732312011718750e+02,
                      le:4.1233471679687500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.1953826904296875e+02,
                      le:2.4126362609863281e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.9602362060546875e+02,
                      le:9.6415877342224121e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.0584548950195312e+01,
                      le:2.1063580322265625e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.4230700683593750e+02,
                      le:4.6622711181640625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.8899615478515625e+02,
                      le:3.9247164916992188e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5600360107421875e+02,
                      le:3.2425567626953125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.2709895324707031e+02,
                      le:6.3815026855468750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5708403320312500e+03,
                      le:3.1573403930664062e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5559943847656250e+03,
                      le:2.1286119079589844e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.2349982910156250e+03,
                      le:1.9766438293457031e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.3931877441406250e+03,
                      le:1.0204249572753906e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2422030029296875e+03,
                      le:5.6251293945312500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.3715583801269531e+01,
                      le:1.3582432556152344e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.6898635864257812e+01,
                      le:6.4033013916015625e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1010157775878906e+02,
                      le:4.6453176879882812e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.1558158874511719e+01,
                      le:4.5585021972656250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.6962348937988281e+01,
                      le:4.7864376068115234e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2135695800781250e+03,
                      le:4.6711102294921875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.9602895507812500e+03,
                      le:1.9958522033691406e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.4535580444335938e+02,
                      le:1.7981079101562500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7228610839843750e+03,
                      le:2.5843750000000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7520291748046875e+03,
                      le:3.3285938262939453e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.3161899566650391e+01,
                      le:4.6375323486328125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.8539451599121094e+01,
                      le:6.7954784631729126e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.2019757080078125e+03,
                      le:4.6195959472656250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.5904187011718750e+02,
                      le:4.0996777343750000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.0107031250000000e+02,
                      le:-3.9074996948242188e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.2587020874023438e+01,
                      le:4.5852294564247131e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.8355201721191406e+01,
                      le:1.1066530644893646e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.8237297058105469e+01,
                      le:5.7772070312500000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.9489532470703125e+01,
                      le:9.4281013488769531e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.4751153564453125e+02,
                      le:5.3835430908203125e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.9224678039550781e+01,
                      le:1.7046875000000000e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.2834396362304688e+01,
                      le:4.7238153076171875e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6069932937622070e+01,
                      le:4.8162023925781250e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5581506347656250e+03,
                      le:2.1733398437500000e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.2784470214843750e+03,
                      le:1.0993754577636719e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.0376058349609375e+03,
                      le:7.7164321899414062e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4122667236328125e+03,
                      le:4.1803900146484375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2887857666015625e+03,
                      le:4.0564712524414062e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.8678570556640625e+02,
                      le:3.1347573852539062e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.5507647705078125e+02,
                      le:1.1492529869079590e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.2208737182617188e+02,
                      le:1.5301943969726562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.9620620727539062e+01,
                      le:7.4595054626464844e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.3081799316406250e+02,
                      le:1.3375387191772461e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3236376953125000e+02,
                      le:4.8084619140625000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2665682220458984e+02,
                      le:6.2714965820312500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.6530296325683594e+01,
                      le:9.2443871498107910e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:6.5134094238281250e+01,
                      le:7.9587933349609375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.7579095458984375e+02,
                      le:9.2666697502136230e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4904786376953125e+03,
                      le:4.2043377685546875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6070745849609375e+03,
                      le:2.2858593750000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3785006103515625e+03,
                      le:3.6851116943359375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.2510119628906250e+02,
                      le:3.5199389648437500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.7060913085937500e+01,
                      le:1.1065463256835938e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.0044616699218750e+02,
                      le:4.7638134765625000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.0711868286132812e+02,
                      le:4.1780133056640625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.0942581176757812e+02,
                      le:2.7102349853515625e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.4313201904296875e+02,
                      le:-3.0890625000000000e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.3596380615234375e+02,
                      le:2.8730917358398438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2787081909179688e+02,
                      le:1.8976959228515625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3290112304687500e+02,
                      le:5.0948321819305420e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2703256225585938e+02,
                      le:2.0481365966796875e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.0836456298828125e+01,
                      le:-7.8323440551757812e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.1995712280273438e+02,
                      le:4.3334289550781250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.4024829101562500e+02,
                      le:2.9469604492187500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.9988290405273438e+02,
                      le:4.1671514892578125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.0093316650390625e+02,
                      le:6.1355407714843750e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.0993171691894531e+01,
                      le:4.4098388671875000e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.2125541687011719e+01,
                      le:2.8172728419303894e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0679753875732422e+02,
                      le:7.1126171875000000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1948906250000000e+03,
                      le:1.8525640869140625e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.3833444824218750e+03,
                      le:1.5996472167968750e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7650822753906250e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5556599121093750e+03,
                      le:1.2897796630859375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.1340449218750000e+03,
                      le:4.6804937744140625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.7432451171875000e+03,
                      le:6.3924328613281250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.7439314270019531e+02,
                      le:6.8126049804687500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2064564514160156e+02,
                      le:3.3927502441406250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.4520111083984375e+01,
                      le:2.2515460205078125e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.6271255493164062e+01,
                      le:3.0943140387535095e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3038853454589844e+02,
                      le:8.1796875000000000e+00 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.3016027832031250e+02,
                      le:-5.1273437500000000e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2741058349609375e+02,
                      le:-6.7692184448242188e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1778983306884766e+02,
                      le:-9.1204689025878906e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.5387214660644531e+01,
                      le:4.6301448345184326e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.3211585998535156e+01,
                      le:4.0581237792968750e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.7416313171386719e+01,
                      le:7.0524951171875000e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.0229297637939453e+01,
                      le:6.9220214843750000e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.0388525390625000e+02,
                      le:3.8669293212890625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.8132421875000000e+02,
                      le:3.8725457763671875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.7553912353515625e+02,
                      le:1.3727449035644531e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.1308262634277344e+02,
                      le:2.8008029174804688e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.7215667724609375e+01,
                      le:2.9040325927734375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.6457855224609375e+01,
                      le:8.4975934028625488e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.2284408569335938e+01,
                      le:5.7634130859375000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.2566032409667969e+01,
                      le:6.7286223173141479e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6230218505859375e+03,
                      le:2.0831878662109375e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6085975341796875e+03,
                      le:9.6725242614746094e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3929296875000000e+02,
                      le:2.6370101928710938e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.4406410217285156e+01,
                      le:4.2509289550781250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.8964294433593750e+01,
                      le:1.0662813568115234e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.5479820251464844e+01,
                      le:2.4036386108398438e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.9561294555664062e+01,
                      le:2.9155465698242188e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.0644115447998047e+01,
                      le:2.0139215087890625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.9853614807128906e+01,
                      le:5.7141528320312500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5148435058593750e+03,
                      le:1.6957272338867188e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.3226208496093750e+02,
                      le:1.6070486450195312e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.8773956298828125e+01,
                      le:1.1909333038330078e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.9257114257812500e+03,
                      le:1.8444546508789062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.4366157226562500e+03,
                      le:7.4221351623535156e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6225163574218750e+03,
                      le:2.8761096954345703e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.2514495849609375e+02,
                      le:4.5481723022460938e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.0729113769531250e+02,
                      le:7.0609378814697266e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.9252276611328125e+02,
                      le:4.8375354003906250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5757798767089844e+02,
                      le:6.6558728027343750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.0926536560058594e+01,
                      le:6.7944122314453125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.6442230224609375e+01,
                      le:4.7103750610351562e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.3012586975097656e+02,
                      le:2.7773333740234375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2033126831054688e+02,
                      le:7.1887182617187500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.6622997283935547e+01,
                      le:1.7629319429397583e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.2179924011230469e+01,
                      le:9.3290483951568604e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.8681652832031250e+02,
                      le:6.7014746093750000e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.3809843063354492e+01,
                      le:8.4940123558044434e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.2492431640625000e+03,
                      le:8.7839698791503906e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.0069024047851562e+03,
                      le:9.7145980596542358e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0167466430664062e+03,
                      le:4.5545910644531250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0106143188476562e+03,
                      le:4.0710848999023438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:8.3738891601562500e+01,
                      le:5.8033290863037109e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.7245785522460938e+02,
                      le:2.7108023071289062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8227307128906250e+02,
                      le:2.3376321411132812e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.6195742797851562e+02,
                      le:2.6996135711669922e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.2394805908203125e+01,
                      le:3.2939715576171875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.1662149047851562e+02,
                      le:3.6548388671875000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7412207031250000e+02,
                      le:4.7010729980468750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.5913856506347656e+01,
                      le:2.5528425598144531e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.3973991394042969e+01,
                      le:4.1341119384765625e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.4073404541015625e+03,
                      le:4.5018432617187500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.3681601562500000e+03,
                      le:3.2310440063476562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1491485595703125e+03,
                      le:4.8589349365234375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.1418220214843750e+03,
                      le:3.0039056396484375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0827087402343750e+03,
                      le:2.5704336547851562e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.2331977844238281e+01,
                      le:2.7406353759765625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8175765991210938e+01,
                      le:9.8992187500000000e+01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.6678625488281250e+02,
                      le:2.2763946533203125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.8423999023437500e+02,
                      le:3.3888925170898438e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6893270874023438e+02,
                      le:1.9354574584960938e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.9843002319335938e+01,
                      le:3.4650012207031250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0881243133544922e+02,
                      le:2.7202575683593750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:6.0928173065185547e+01,
                      le:4.5400017499923706e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.9331008911132812e+01,
                      le:3.5432028770446777e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.5618109130859375e+02,
                      le:3.7894946336746216e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.4305966796875000e+03,
                      le:9.6796524524688721e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.1883471679687500e+02,
                      le:2.0831878662109375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.0974505615234375e+02,
                      le:2.1402107238769531e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.2023504638671875e+02,
                      le:2.8374688720703125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.9847229003906250e+02,
                      le:2.6454092407226562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.0825050354003906e+01,
                      le:4.3052026367187500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.2467498779296875e+01,
                      le:4.0492575073242188e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.6437805175781250e+01,
                      le:2.0003994750976562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.4466865539550781e+01,
                      le:3.0809033203125000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.0973500976562500e+03,
                      le:1.8323748779296875e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5485900878906250e+03,
                      le:3.6868130493164062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6117246093750000e+03,
                      le:2.1286119079589844e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.5299592285156250e+03,
                      le:2.6192864990234375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.2540686035156250e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6102164306640625e+03,
                      le:7.1959373474121094e+01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6185058593750000e+02,
                      le:4.0346868896484375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.4031921386718750e+01,
                      le:2.7957672119140625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4397966308593750e+03,
                      le:5.0970880126953125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.8647967529296875e+02,
                      le:4.9458728027343750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.3415014648437500e+02,
                      le:3.4619812011718750e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.4084014892578125e+01,
                      le:4.6442071533203125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.5074935913085938e+01,
                      le:4.5585021972656250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.1673767089843750e+02,
                      le:6.6471338272094727e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.7171606445312500e+02,
                      le:4.7646691894531250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.4163612365722656e+01,
                      le:4.4826602172851562e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2196636962890625e+02,
                      le:4.5658248901367188e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.1026199340820312e+01,
                      le:2.5541375732421875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.7206375122070312e+01,
                      le:4.5302951049804688e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.3495033264160156e+02,
                      le:5.8932153320312500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.7816659927368164e+01,
                      le:2.6048642396926880e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.0394332885742188e+01,
                      le:6.2864279747009277e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6393664550781250e+02,
                      le:7.0402514648437500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.9186286926269531e+01,
                      le:4.6635485839843750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5715992736816406e+02,
                      le:7.5841577148437500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.4956558227539062e+01,
                      le:3.1388735961914062e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.8018775939941406e+01,
                      le:5.2767884731292725e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.5701560974121094e+01,
                      le:3.5447159409523010e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.0688011169433594e+01,
                      le:7.3685278320312500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4787963867187500e+03,
                      le:1.6125140380859375e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4470137939453125e+03,
                      le:2.8219842529296875e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4926143798828125e+03,
                      le:2.5722094726562500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.1936016082763672e+01,
                      le:1.3889547729492188e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.5321266174316406e+01,
                      le:3.9668554687500000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.1825767517089844e+01,
                      le:3.9714105224609375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.2669124603271484e+01,
                      le:5.2505761718750000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.6897918701171875e+01,
                      le:2.5355026245117188e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.2900592803955078e+01,
                      le:5.7712426757812500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.0856665039062500e+03,
                      le:1.8443905639648438e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.5132082519531250e+03,
                      le:1.7792846679687500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.7001629638671875e+02,
                      le:2.0821876525878906e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.1777976074218750e+03,
                      le:2.0734732055664062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.6976915283203125e+03,
                      le:2.5226283264160156e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5626094970703125e+03,
                      le:4.6804937744140625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.6530322265625000e+02,
                      le:5.1670886993408203e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1702235412597656e+02,
                      le:4.6724969482421875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.1979455566406250e+02,
                      le:4.3658554077148438e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.7650764465332031e+01,
                      le:9.1794955730438232e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.3349899291992188e+01,
                      le:-2.6359376907348633e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.8820011138916016e+01,
                      le:2.3902352905273438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:9.5821563720703125e+02,
                      le:5.6206458806991577e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.8582196044921875e+02,
                      le:4.2448718261718750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.1584271240234375e+02,
                      le:5.0027947998046875e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.4123339843750000e+02,
                      le:5.4972696304321289e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.4050318908691406e+02,
                      le:8.5403132438659668e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.2633415222167969e+01,
                      le:7.2451666259765625e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.7126632690429688e+01,
                      le:6.9220214843750000e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.9272137451171875e+02,
                      le:4.7924999237060547e+01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.4774334716796875e+02,
                      le:2.6925241088867188e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.5004101562500000e+02,
                      le:6.9113916015625000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8683728027343750e+02,
                      le:4.2894204711914062e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3770743408203125e+03,
                      le:2.8374688720703125e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4303930664062500e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3954995117187500e+03,
                      le:6.5708605957031250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.3860045166015625e+03,
                      le:9.9788355827331543e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.8393414306640625e+02,
                      le:5.4580859375000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.8280316162109375e+02,
                      le:2.8113500976562500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.6705333709716797e+01,
                      le:2.1680060029029846e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.6541152954101562e+01,
                      le:4.2466485595703125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6208696289062500e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.8313415527343750e+02,
                      le:1.7286328125000000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.0131950378417969e+01,
                      le:1.7733392333984375e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1156848144531250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.0602375488281250e+03,
                      le:2.0944558715820312e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3335393066406250e+03,
                      le:4.3189337158203125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3807773437500000e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.9269335937500000e+02,
                      le:6.5211108398437500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.1175946044921875e+02,
                      le:2.7563107299804688e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4711091613769531e+02,
                      le:5.4615569114685059e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9604302978515625e+02,
                      le:8.7593746185302734e+00 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4574703979492188e+02,
                      le:6.9603869628906250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4555914306640625e+02,
                      le:6.7064721679687500e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2237573242187500e+02,
                      le:3.0371862792968750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2003451538085938e+02,
                      le:4.4719793701171875e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.8121780395507812e+01,
                      le:4.5962365722656250e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.5615947723388672e+01,
                      le:2.6612103271484375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.7648303985595703e+01,
                      le:4.6896612548828125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.1253604888916016e+01,
                      le:5.0294671630859375e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.1918495178222656e+01,
                      le:7.0972314453125000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5477774620056152e+01,
                      le:3.9515621185302734e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.6459947509765625e+03,
                      le:1.1200523376464844e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7054622802734375e+03,
                      le:4.9417449951171875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7049243164062500e+03,
                      le:2.9101403808593750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6915734863281250e+03,
                      le:1.9507580566406250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.3267994689941406e+02,
                      le:2.2515155029296875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.9955889892578125e+02,
                      le:4.1021453857421875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.3170166015625000e+01,
                      le:4.2013378906250000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.6500190734863281e+01,
                      le:1.6571966552734375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.6094787597656250e+01,
                      le:5.5450618267059326e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.1949623107910156e+01,
                      le:2.7065661621093750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.0394332885742188e+01,
                      le:6.1342626953125000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1702526855468750e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2601638183593750e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.5789422607421875e+02,
                      le:3.3465182495117188e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.8016308593750000e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.6137637939453125e+03,
                      le:2.4156805419921875e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.4126106262207031e+01,
                      le:1.2390268707275391e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.0528237304687500e+03,
                      le:3.4925003051757812e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.4469818115234375e+02,
                      le:4.3046650290489197e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6731512451171875e+02,
                      le:4.8084619140625000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.0954494476318359e+01,
                      le:1.2510938262939453e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.8637195587158203e+01,
                      le:8.5240432739257812e+01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3934909057617188e+02,
                      le:7.9574548339843750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.7670166015625000e+02,
                      le:3.1664025878906250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7583537292480469e+02,
                      le:6.6988208007812500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.1706787109375000e+01,
                      le:6.5560144042968750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.7397438049316406e+01,
                      le:1.8893253326416016e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.1473687744140625e+02,
                      le:2.6565368652343750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.3865710449218750e+02,
                      le:6.5529107666015625e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.1960639953613281e+01,
                      le:2.0628666877746582e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.2053249359130859e+01,
                      le:5.1040429687500000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.1180427551269531e+01,
                      le:4.6206140136718750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.3121078491210938e+01,
                      le:7.5050973892211914e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.9622142791748047e+01,
                      le:4.8206344604492188e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6985535888671875e+03,
                      le:4.6844445800781250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.6995493164062500e+03,
                      le:8.3656935021281242e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6685137939453125e+03,
                      le:4.5253729248046875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.0001514434814453e+01,
                      le:8.4397655725479126e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2875039672851562e+02,
                      le:1.9218637084960938e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.8117500305175781e+01,
                      le:4.4068865966796875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5421466064453125e+03,
                      le:1.3255088329315186e+00 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6110520019531250e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6373867187500000e+03,
                      le:4.9875567626953125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6174976806640625e+03,
                      le:5.7292669677734375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6213232421875000e+03,
                      le:2.8343643188476562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.5738598632812500e+02,
                      le:4.3307641601562500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5630450439453125e+02,
                      le:2.8963626098632812e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4902902221679688e+02,
                      le:6.3373708724975586e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.8155927658081055e+01,
                      le:8.2176119089126587e-02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.7369289398193359e+01,
                      le:7.1393457031250000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.9853614807128906e+01,
                      le:3.9711813354492188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.5643530273437500e+03,
                      le:4.0551452636718750e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.5990893554687500e+02,
                      le:1.2415116280317307e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.7617079162597656e+02,
                      le:3.9414294433593750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1804924774169922e+02,
                      le:5.0732525634765625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.4231689453125000e+01,
                      le:4.6341558837890625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.1067062377929688e+01,
                      le:7.0116510009765625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.7294757843017578e+01,
                      le:6.6834240722656250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.8228836059570312e+01,
                      le:7.6193670654296875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.9122003173828125e+02,
                      le:1.3964093017578125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.9237426757812500e+01,
                      le:7.5987152099609375e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.4603684082031250e+03,
                      le:1.6180810546875000e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2499841308593750e+03,
                      le:2.3605279541015625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7797066650390625e+03,
                      le:4.3839215087890625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0398693847656250e+03,
                      le:4.0621740722656250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8885158691406250e+03,
                      le:2.1741290283203125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.0584121704101562e+02,
                      le:1.2356786429882050e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.2247338867187500e+02,
                      le:2.6693011474609375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5963524818420410e+01,
                      le:1.2794961547851562e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6383372802734375e+03,
                      le:2.9103125000000000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.3402229309082031e+01,
                      le:2.5706585693359375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.7305029296875000e+02,
                      le:2.7206762695312500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.8310900878906250e+02,
                      le:3.7756248474121094e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.7130718994140625e+02,
                      le:1.6224490356445312e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7848876953125000e+02,
                      le:2.8875311279296875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.6026599121093750e+02,
                      le:2.0122735595703125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.9463775634765625e+02,
                      le:-1.0059374809265137e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2306218719482422e+02,
                      le:8.5877645015716553e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.3408725738525391e+01,
                      le:4.4557762145996094e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.2556001663208008e+01,
                      le:4.7724920654296875e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4817765235900879e+01,
                      le:7.3722714185714722e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2173243713378906e+02,
                      le:4.5136773681640625e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2050310516357422e+02,
                      le:3.1664025878906250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2377587890625000e+02,
                      le:4.1613246917724609e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.1499053955078125e+02,
                      le:4.6373394775390625e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0935439300537109e+02,
                      le:5.9909863281250000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.2107093811035156e+01,
                      le:5.8520422363281250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9292430877685547e+01,
                      le:4.5863006591796875e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.7314398193359375e+02,
                      le:6.6296044921875000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.7939216613769531e+01,
                      le:4.9548794555664062e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.9267111206054688e+02,
                      le:1.5191934204101562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5108947753906250e+01,
                      le:3.5062872314453125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.2847871093750000e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5879748535156250e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4062751464843750e+03,
                      le:3.0380331420898438e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2787138671875000e+03,
                      le:4.6711102294921875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.7028122558593750e+03,
                      le:7.9683937072753906e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.2898422241210938e+01,
                      le:2.8134374618530273e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6856759033203125e+03,
                      le:2.3139060974121094e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8767629623413086e+01,
                      le:2.4125016784667969e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6769184570312500e+03,
                      le:3.8440509033203125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6383505859375000e+03,
                      le:3.1325000762939453e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.7412719726562500e+01,
                      le:4.5581164550781250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.0131950378417969e+01,
                      le:4.6137866210937500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.9237744140625000e+02,
                      le:7.2297326660156250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.8650921630859375e+02,
                      le:4.3148028564453125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.8503990173339844e+01,
                      le:1.0205000305175781e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.7473345947265625e+02,
                      le:2.7942919921875000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.5142535400390625e+02,
                      le:6.9816485595703125e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.0314514160156250e+01,
                      le:7.0086181640625000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.0050148010253906e+01,
                      le:7.0579498291015625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.5963524818420410e+01,
                      le:7.5961792469024658e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5620625305175781e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4340377807617188e+02,
                      le:6.8289453125000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.8759681701660156e+01,
                      le:7.5178833007812500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.6133857727050781e+01,
                      le:4.1974380493164062e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.7890575408935547e+01,
                      le:5.2723864746093750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.6814210205078125e+03,
                      le:2.0058200073242188e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6152512207031250e+03,
                      le:4.0159823608398438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.6132264404296875e+03,
                      le:3.3747967529296875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6155429687500000e+03,
                      le:5.7292669677734375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.6116632080078125e+03,
                      le:2.7544390869140625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.9775653076171875e+02,
                      le:3.9842486572265625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.8575378417968750e+02,
                      le:4.1311645507812500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2668460845947266e+02,
                      le:2.9304687500000000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3696704101562500e+02,
                      le:4.9417449951171875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1086888885498047e+02,
                      le:2.9155465698242188e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.1228006744384766e+02,
                      le:2.1684527587890625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.5032554626464844e+01,
                      le:2.6961907958984375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4624401855468750e+03,
                      le:1.4920377731323242e-01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4666660156250000e+03,
                      le:6.1368942260742188e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0729936523437500e+03,
                      le:5.0000002374872565e-04 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.8567791748046875e+02,
                      le:4.0356280517578125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4497505187988281e+02,
                      le:4.5349353027343750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.8864120483398438e+01,
                      le:7.0000076293945312e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2054052734375000e+02,
                      le:4.7913665771484375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.0715515136718750e+01,
                      le:-4.5999984741210938e+00 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.4647283935546875e+02,
                      le:2.6246378198266029e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.1401660156250000e+02,
                      le:2.6908337402343750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.7060913085937500e+01,
                      le:4.8194592285156250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.7007492065429688e+01,
                      le:2.2644062805175781e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.5745986938476562e+01,
                      le:-3.3489059448242188e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.4351348876953125e+01,
                      le:4.8241564941406250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5746486663818359e+01,
                      le:6.9066911935806274e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.1729807128906250e+03,
                      le:3.6882098388671875e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5936761474609375e+03,
                      le:2.1286119079589844e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.4948972167968750e+03,
                      le:2.3288284301757812e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.4268518066406250e+02,
                      le:3.4300482177734375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7548502197265625e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.2406297607421875e+03,
                      le:5.0973303222656250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2742161865234375e+03,
                      le:2.4597903442382812e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.1779974365234375e+02,
                      le:2.0504391479492188e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.9868939208984375e+02,
                      le:6.0171087646484375e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.4426858520507812e+02,
                      le:3.2026470947265625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0759293365478516e+02,
                      le:4.6785617065429688e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.4659034729003906e+01,
                      le:4.6276580810546875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1311164093017578e+02,
                      le:4.9274108886718750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.9190368652343750e+01,
                      le:5.1655145263671875e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.4986907958984375e+01,
                      le:8.4020336914062500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.1825685501098633e+01,
                      le:5.0454485416412354e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.2416957855224609e+01,
                      le:4.6301448345184326e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0321708679199219e+02,
                      le:4.8755804443359375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:9.2410560607910156e+01,
                      le:6.6252734375000000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0428561401367188e+02,
                      le:4.3334289550781250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.5875905761718750e+03,
                      le:8.1947235107421875e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.7636370849609375e+02,
                      le:4.9000186157226562e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.3346600341796875e+02,
                      le:3.5961322021484375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.1685018920898438e+02,
                      le:4.1674468994140625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.1729879760742188e+02,
                      le:3.2622692871093750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.0303062438964844e+01,
                      le:6.7095489501953125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.5574264526367188e+01,
                      le:4.4206082153320312e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0051574707031250e+02,
                      le:8.5105169677734375e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.0259037017822266e+01,
                      le:6.9837265014648438e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.0788579101562500e+03,
                      le:4.3877532958984375e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0890897216796875e+03,
                      le:2.0045669555664062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1633859863281250e+03,
                      le:4.6241973876953125e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.3213229370117188e+02,
                      le:6.4889892578125000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.0597695922851562e+02,
                      le:7.0952987670898438e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.0935379028320312e+01,
                      le:6.7990523576736450e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.7599229736328125e+03,
                      le:1.2274629211425781e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7828859863281250e+03,
                      le:2.1421894836425781e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4417159423828125e+03,
                      le:1.3226196289062500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0542142333984375e+03,
                      le:5.2422225475311279e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0828461914062500e+03,
                      le:7.4087707519531250e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0389337921142578e+02,
                      le:6.0415551757812500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.1748535919189453e+02,
                      le:4.5821636962890625e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.3402229309082031e+01,
                      le:4.6301448345184326e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.1911007690429688e+02,
                      le:4.3959216308593750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9870257568359375e+02,
                      le:4.8137939453125000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1127243041992188e+02,
                      le:2.6303677368164062e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.0965605163574219e+02,
                      le:5.0114892578125000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.2799293518066406e+01,
                      le:5.9616833925247192e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.5649230957031250e+02,
                      le:3.7254312133789062e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.1474700927734375e+02,
                      le:3.6904458618164062e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.1940231323242188e+01,
                      le:6.6187649965286255e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.5364593505859375e+02,
                      le:4.2420196533203125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.9764840698242188e+02,
                      le:8.4974998474121094e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.7663763427734375e+02,
                      le:3.3186468505859375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0149020385742188e+02,
                      le:4.6662493896484375e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.1712509155273438e+02,
                      le:7.4605334472656250e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.1975234985351562e+02,
                      le:5.9129205322265625e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9874374389648438e+02,
                      le:4.6637048339843750e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.8705566406250000e+01,
                      le:4.7214733886718750e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.4297782897949219e+01,
                      le:2.8730917358398438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.9152591705322266e+01,
                      le:6.2923248291015625e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.1986236572265625e+02,
                      le:2.8374688720703125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.0363009643554688e+02,
                      le:3.9531250000000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.1235266113281250e+02,
                      le:2.8746939086914062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.7585681915283203e+01,
                      le:2.2007035827636719e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.8892083740234375e+02,
                      le:2.0853028869628906e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.3840724182128906e+02,
                      le:2.2345745849609375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4105877685546875e+02,
                      le:4.0835559082031250e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.2761062622070312e+01,
                      le:3.9895129394531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.5989895019531250e+03,
                      le:8.1592460632324219e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0398790283203125e+03,
                      le:1.4023905944824219e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1631082153320312e+02,
                      le:4.5624298095703125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.4492004394531250e+01,
                      le:7.0524951171875000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.1266189575195312e+01,
                      le:4.7150790405273438e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.7762184143066406e+01,
                      le:-8.1562423706054688e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.5945529937744141e+01,
                      le:-6.6234359741210938e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3082622070312500e+03,
                      le:1.2368083190917969e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1774108886718750e+03,
                      le:7.3799285888671875e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8808801269531250e+03,
                      le:4.1012493896484375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4838283691406250e+03,
                      le:2.5804840087890625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2597677612304688e+02,
                      le:4.3512496948242188e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.3256851806640625e+03,
                      le:1.7054425048828125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.7802258300781250e+02,
                      le:4.2994363403320312e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.3868194580078125e+02,
                      le:6.1358520507812500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6693431091308594e+02,
                      le:7.0508215332031250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.2018241119384766e+02,
                      le:2.5715634155273438e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.0843605041503906e+01,
                      le:2.0628666877746582e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.9930061340332031e+01,
                      le:4.6709710693359375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4326876831054688e+02,
                      le:5.1569175720214844e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2264271545410156e+02,
                      le:3.1388735961914062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.1434793853759766e+02,
                      le:1.0186058044433594e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.0928678131103516e+02,
                      le:1.4736762642860413e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7353308105468750e+03,
                      le:2.0103182983398438e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4159261474609375e+03,
                      le:4.6880328369140625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.3447973632812500e+03,
                      le:4.2228649902343750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.1281458740234375e+03,
                      le:2.1786828613281250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0812862548828125e+03,
                      le:7.5797500610351562e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.2049972534179688e+02,
                      le:4.2846438598632812e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.2738525390625000e+01,
                      le:2.4396832275390625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.9416241455078125e+02,
                      le:3.0164297485351562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5610212707519531e+02,
                      le:5.3139715576171875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.7024658203125000e+01,
                      le:4.3952813720703125e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.5249407958984375e+02,
                      le:2.3863619995117188e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.5466656494140625e+02,
                      le:3.3928576660156250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1421035003662109e+02,
                      le:4.1983258056640625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.8777511596679688e+01,
                      le:3.0294084548950195e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.7206375122070312e+01,
                      le:2.8418041992187500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.1978959960937500e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.5031853027343750e+03,
                      le:1.4298016357421875e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3377846679687500e+03,
                      le:4.3842572021484375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4625502929687500e+03,
                      le:2.9316488647460938e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9744793701171875e+03,
                      le:6.6062500000000000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.4236784667968750e+03,
                      le:4.0036093139648438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4269725799560547e+01,
                      le:4.3689129638671875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.2576568603515625e+02,
                      le:4.7959729003906250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0377661132812500e+02,
                      le:3.5585787963867188e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.8255853271484375e+02,
                      le:6.2245825195312500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.8849676513671875e+02,
                      le:5.8830865478515625e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.2240100097656250e+02,
                      le:4.6709710693359375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.1068222045898438e+01,
                      le:4.5877276611328125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.7739017486572266e+01,
                      le:1.6194073486328125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.8872104644775391e+01,
                      le:6.7568359375000000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.9496253967285156e+01,
                      le:5.3532087802886963e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.0591938018798828e+01,
                      le:3.7278958129882812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.9172237396240234e+01,
                      le:7.0703590393066406e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.3483032226562500e+02,
                      le:5.0309423828125000e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.9390399932861328e+01,
                      le:7.1252203369140625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.0355251312255859e+01,
                      le:9.8495072126388550e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.2767051696777344e+01,
                      le:7.1126171875000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.3375732421875000e+01,
                      le:2.6048642396926880e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.2300359725952148e+01,
                      le:3.6973370361328125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.0746116638183594e+02,
                      le:9.6592521667480469e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.0701095581054688e+01,
                      le:6.9834692382812500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5207148437500000e+03,
                      le:2.5722186279296875e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5185616455078125e+03,
                      le:1.1472713947296143e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.5174057617187500e+03,
                      le:1.5893449401855469e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.6127438354492188e+02,
                      le:3.7351135253906250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.2298358154296875e+02,
                      le:2.5251272583007812e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.2369697570800781e+01,
                      le:2.4127188110351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.9761703491210938e+01,
                      le:3.2565359497070312e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.0394332885742188e+01,
                      le:4.6347631835937500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.8866432189941406e+01,
                      le:3.9423156738281250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.1202907562255859e+01,
                      le:3.8852276611328125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5940878906250000e+03,
                      le:3.1537176513671875e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1070527343750000e+03,
                      le:3.0380331420898438e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.1802023925781250e+03,
                      le:5.0715248107910156e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.2215161132812500e+02,
                      le:1.5146286459639668e-03 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.0498771667480469e+02,
                      le:4.5624298095703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.0500610351562500e+01,
                      le:5.9298480224609375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.0403984069824219e+01,
                      le:6.2220739746093750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.6770645141601562e+01,
                      le:4.6442071533203125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.7006896972656250e+02,
                      le:7.0268103027343750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.8020703125000000e+02,
                      le:4.1418420410156250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6292377471923828e+01,
                      le:6.4625225830078125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.5720649719238281e+01,
                      le:4.6664746093750000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2175107421875000e+03,
                      le:4.6822888183593750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1688898925781250e+03,
                      le:2.1460311889648438e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8342703857421875e+03,
                      le:3.2421875000000000e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.7497314453125000e+01,
                      le:6.7516625976562500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1814609527587891e+01,
                      le:9.6549117565155029e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.0355251312255859e+01,
                      le:-3.3325000762939453e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8192749023437500e+03,
                      le:6.8942816162109375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.8205046386718750e+03,
                      le:4.5004812622070312e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.6245418548583984e+01,
                      le:4.4411776733398438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.6105117797851562e+02,
                      le:4.0621044921875000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.9688781738281250e+01,
                      le:3.0809033203125000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0347877197265625e+03,
                      le:4.9886886596679688e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.1079541015625000e+02,
                      le:8.4192407131195068e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.6959643554687500e+02,
                      le:2.4100100708007812e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.7105364990234375e+02,
                      le:6.9567260742187500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.0852447509765625e+01,
                      le:3.1182397460937500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0436621093750000e+02,
                      le:4.9187805175781250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.1284278869628906e+01,
                      le:5.0367796421051025e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.9377212524414062e+01,
                      le:7.0681414794921875e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.7182319641113281e+01,
                      le:-9.4085937500000000e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.6279510498046875e+02,
                      le:4.7149194335937500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.8920513916015625e+02,
                      le:2.2158920288085938e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.6006506347656250e+02,
                      le:8.4299600124359131e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.1120174407958984e+01,
                      le:5.9341784667968750e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.0444950103759766e+01,
                      le:6.4564064025878906e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.6276528320312500e+03,
                      le:1.0993754577636719e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5983505859375000e+03,
                      le:3.1573403930664062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2167164306640625e+03,
                      le:2.7402825927734375e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1020336914062500e+03,
                      le:4.2088949584960938e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.0318636474609375e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5609149169921875e+03,
                      le:6.2243400573730469e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.0291381835937500e+03,
                      le:9.1981047391891479e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.8053131103515625e+02,
                      le:5.1033996582031250e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.6930416107177734e+01,
                      le:6.7095065116882324e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.6985882568359375e+02,
                      le:6.7888221740722656e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.7441096496582031e+02,
                      le:1.2265002441406250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.5232617187500000e+02,
                      le:2.1451579284667969e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.4278558349609375e+02,
                      le:4.7236169433593750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.0536779785156250e+02,
                      le:2.0696965026855469e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.8114987182617188e+02,
                      le:1.3255088329315186e+00 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.8008306884765625e+02,
                      le:1.5858925879001617e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.6281745910644531e+01,
                      le:4.0541827392578125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.7296867370605469e+01,
                      le:3.9017828369140625e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.2001197814941406e+01,
                      le:3.0809033203125000e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.2872204589843750e+02,
                      le:6.0966326904296875e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.4876416015625000e+02,
                      le:5.0073724365234375e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.9945256042480469e+02,
                      le:4.8765341186523438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3257305908203125e+02,
                      le:5.9936791992187500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.2430847167968750e+02,
                      le:4.5585021972656250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0325367736816406e+02,
                      le:6.7077899169921875e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.5205772399902344e+01,
                      le:9.0164398193359375e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.3386344909667969e+01,
                      le:4.6358135986328125e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.4004348754882812e+01,
                      le:-2.0776561737060547e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3368974304199219e+02,
                      le:4.2824518680572510e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2761231231689453e+02,
                      le:9.6592521667480469e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.4800102233886719e+01,
                      le:9.1278076171875000e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:6.4924880981445312e+01,
                      le:4.3480238318443298e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.8382339477539062e+01,
                      le:2.0481365966796875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.8144729614257812e+01,
                      le:7.4159106445312500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6353713378906250e+03,
                      le:1.7954951477050781e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.9343804931640625e+02,
                      le:1.4343014526367188e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.9073386230468750e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.1093679199218750e+03,
                      le:2.0773815917968750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.8180682373046875e+03,
                      le:4.5329494476318359e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.3603208007812500e+03,
                      le:5.0222718715667725e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.3246653747558594e+02,
                      le:4.4748529052734375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.6606819152832031e+01,
                      le:-1.9328126907348633e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.0751848220825195e+01,
                      le:4.7214154052734375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.5089726257324219e+02,
                      le:6.1650109863281250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.2916256713867188e+02,
                      le:9.8404449462890625e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.9496330261230469e+02,
                      le:3.1182397460937500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.1265872955322266e+01,
                      le:6.6275782883167267e-02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.2232524414062500e+03,
                      le:3.0282296752929688e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2444968261718750e+03,
                      le:5.0578289794921875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2504743652343750e+03,
                      le:-9.5921878814697266e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7864744186401367e+01,
                      le:2.9876467895507812e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.2515654296875000e+03,
                      le:4.8469482421875000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.3730243682861328e+01,
                      le:6.8847521972656250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2543299560546875e+03,
                      le:4.3995721435546875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1029184570312500e+03,
                      le:2.9780969238281250e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.0584838867187500e+02,
                      le:3.8453313209174667e-06 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.7874626159667969e+01,
                      le:4.7171502685546875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.8031695556640625e+02,
                      le:4.6162683105468750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0950280761718750e+02,
                      le:6.6685137939453125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.1228082275390625e+02,
                      le:8.5697357177734375e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.5592163085937500e+01,
                      le:8.6414636230468750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9.6809646606445312e+01,
                      le:5.0474731445312500e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.0131950378417969e+01,
                      le:7.1070672607421875e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4972109375000000e+03,
                      le:2.6464657592773438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4967604980468750e+03,
                      le:2.0686080932617188e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4815781250000000e+03,
                      le:2.8357653808593750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.6619220733642578e+01,
                      le:4.3307641601562500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.4009387969970703e+01,
                      le:4.5833259820938110e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.5779922485351562e+01,
                      le:4.0030728149414062e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.1813829421997070e+01,
                      le:3.0809033203125000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.4896720886230469e+01,
                      le:3.7720791625976562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.5919570312500000e+03,
                      le:4.0727775573730469e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0661661376953125e+03,
                      le:1.4023905944824219e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2706746673583984e+02,
                      le:6.7095489501953125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.8270893096923828e+01,
                      le:6.5358752441406250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.9010505676269531e+01,
                      le:1.7247919082641602e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.0127268981933594e+02,
                      le:4.7890072631835938e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.5561256408691406e+01,
                      le:6.4710534667968750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.2907019042968750e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6945292968750000e+03,
                      le:3.7185559082031250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6813819580078125e+03,
                      le:3.3366842651367188e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.1531103515625000e+02,
                      le:2.0250312805175781e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.7399757385253906e+02,
                      le:9.1374038696289062e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.2799293518066406e+01,
                      le:3.0044516921043396e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.3411447143554688e+02,
                      le:3.7147363281250000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1910593261718750e+03,
                      le:4.3325402832031250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8204626464843750e+03,
                      le:4.7859783935546875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8323714599609375e+03,
                      le:2.4983370971679688e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.2423152160644531e+02,
                      le:4.7149194335937500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.3725708007812500e+01,
                      le:4.6841058349609375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.7513671875000000e+02,
                      le:-1.0059374809265137e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.1928197479248047e+02,
                      le:8.5462701320648193e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.4458496093750000e+01,
                      le:1.4097781372070312e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4145699501037598e+01,
                      le:1.2344398498535156e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1339452362060547e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0421578979492188e+02,
                      le:3.1182397460937500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0282497406005859e+02,
                      le:5.0384729003906250e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0545299530029297e+02,
                      le:3.1664025878906250e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.4123935699462891e+01,
                      le:1.0830218505859375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.8722729492187500e+02,
                      le:3.8954406738281250e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.4358496093750000e+02,
                      le:4.4676876831054688e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.3807348632812500e+02,
                      le:1.2546923160552979e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.3692413330078125e+01,
                      le:7.0499938964843750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.9921241760253906e+01,
                      le:5.1741717529296875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.0796165466308594e+01,
                      le:5.8520422363281250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.7626069335937500e+03,
                      le:8.1947235107421875e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1942324218750000e+03,
                      le:4.9000186157226562e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2030114746093750e+03,
                      le:1.2444496154785156e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.4241073608398438e+01,
                      le:4.5349353027343750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.4246391296386719e+01,
                      le:4.6453176879882812e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.8637195587158203e+01,
                      le:4.9127795410156250e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.0773239135742188e+01,
                      le:8.5105169677734375e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.5315567016601562e+01,
                      le:1.8893253326416016e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.4720551757812500e+03,
                      le:7.3799285888671875e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8475208740234375e+03,
                      le:1.5783409118652344e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8598657226562500e+03,
                      le:4.4098388671875000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.3616911621093750e+03,
                      le:2.9002966308593750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0735825195312500e+03,
                      le:-3.3465625762939453e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0912844238281250e+03,
                      le:2.5286743164062500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.0257572174072266e+01,
                      le:2.4712039184570312e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.0925561523437500e+02,
                      le:4.2359375000000000e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.9666397094726562e+02,
                      le:5.7921075820922852e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4269725799560547e+01,
                      le:4.5797833251953125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0099455261230469e+02,
                      le:3.1764923095703125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.9838809204101562e+02,
                      le:2.5303767395019531e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.9857373046875000e+02,
                      le:5.0896200561523438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7357122802734375e+02,
                      le:5.0547082519531250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.7633172607421875e+02,
                      le:3.3355905151367188e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.9817608642578125e+02,
                      le:4.6247583007812500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.7222393798828125e+02,
                      le:2.7620623779296875e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0444062042236328e+02,
                      le:4.8141448974609375e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.2701797485351562e+01,
                      le:8.2074248790740967e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.2541629791259766e+01,
                      le:-2.6979688644409180e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.5531776428222656e+01,
                      le:4.5139892578125000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.4911746978759766e+01,
                      le:2.6570227050781250e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.3874469757080078e+01,
                      le:6.8461169433593750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.2308452606201172e+01,
                      le:-5.8543750762939453e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.1314208984375000e+01,
                      le:6.6706188964843750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.9783985137939453e+01,
                      le:1.3198570251464844e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.0385440826416016e+01,
                      le:6.8289453125000000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.7415140151977539e+01,
                      le:2.4844999694824219e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5420084228515625e+03,
                      le:3.8214971923828125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.6241113281250000e+02,
                      le:3.4380722045898438e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.3768392944335938e+02,
                      le:3.1436260986328125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.4191421508789062e+01,
                      le:3.1081707763671875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.1172991943359375e+02,
                      le:2.0687478637695312e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5949366455078125e+03,
                      le:4.7673553466796875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.4641660156250000e+03,
                      le:2.1737716674804688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.4697756347656250e+03,
                      le:4.7402941894531250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5135372314453125e+03,
                      le:2.6496716308593750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.2874337768554688e+02,
                      le:5.3274157714843750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.3854099273681641e+01,
                      le:4.8720611572265625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.0103195190429688e+02,
                      le:1.7258959960937500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.0876062011718750e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4813261718750000e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.1193632812500000e+03,
                      le:2.0914970397949219e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1627807617187500e+03,
                      le:3.4324484252929688e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4793366699218750e+03,
                      le:3.9883715820312500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.4375828857421875e+03,
                      le:3.1528381347656250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3111740722656250e+03,
                      le:1.7472500610351562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.6705333709716797e+01,
                      le:8.7716770172119141e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.9300570678710938e+02,
                      le:4.7495568847656250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0317285919189453e+02,
                      le:4.8445706176757812e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2799881591796875e+03,
                      le:4.6822888183593750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.2995867919921875e+02,
                      le:4.3667962646484375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.8739356994628906e+01,
                      le:6.8126049804687500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.8254196166992188e+01,
                      le:2.2551351928710938e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.1065689086914062e+01,
                      le:9.9283230304718018e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.1753841400146484e+01,
                      le:2.7099579572677612e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.8616683959960938e+01,
                      le:4.5747509765625000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.8218963623046875e+02,
                      le:7.2478350830078125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.0329370117187500e+02,
                      le:4.6608361816406250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.8931146240234375e+02,
                      le:2.7942919921875000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.1268089294433594e+01,
                      le:7.9731535911560059e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.9470108032226562e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.7945216369628906e+02,
                      le:1.1066530644893646e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.9768669128417969e+01,
                      le:2.7126818847656250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.8938861846923828e+01,
                      le:7.7111862182617188e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.7647697448730469e+01,
                      le:2.9285382080078125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5019490966796875e+03,
                      le:4.2083074951171875e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4670911865234375e+03,
                      le:2.8616250610351562e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.4564790039062500e+03,
                      le:9.6796524524688721e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.9620092773437500e+02,
                      le:2.1060017395019531e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.2966373443603516e+01,
                      le:3.9102600097656250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.7473120117187500e+02,
                      le:9.3257397413253784e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.8889034271240234e+01,
                      le:4.2167968750000000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.0659889221191406e+01,
                      le:8.6347180604934692e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.8430923461914062e+01,
                      le:3.9858581542968750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.6533638000488281e+01,
                      le:4.6447033691406250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.1528959960937500e+03,
                      le:1.8526669311523438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.6495754394531250e+03,
                      le:3.6849169921875000e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5578732910156250e+03,
                      le:1.6084896850585938e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2637553710937500e+03,
                      le:4.6844445800781250e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6845806884765625e+03,
                      le:2.0992190457036486e-06 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.8259277343750000e+01,
                      le:4.5624298095703125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6757004394531250e+03,
                      le:4.6094677734375000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.7294878005981445e+01,
                      le:2.7552856445312500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.4631093978881836e+01,
                      le:2.1440148925781250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.3066054344177246e+01,
                      le:9.4667035341262817e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.0359057617187500e+02,
                      le:4.2336466908454895e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7105801391601562e+02,
                      le:5.2557702636718750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0077113342285156e+02,
                      le:4.5230331420898438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0920330810546875e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0435624694824219e+02,
                      le:2.9629412841796875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0439537811279297e+02,
                      le:6.4923156738281250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.6237281799316406e+01,
                      le:6.5560144042968750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:6.3345924377441406e+01,
                      le:6.2724374234676361e-02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.4945855712890625e+02,
                      le:2.4983428955078125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.6314703369140625e+02,
                      le:6.0131176757812500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.5249151611328125e+02,
                      le:1.9452049255371094e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.5193548583984375e+02,
                      le:5.0836845397949219e+01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5963524818420410e+01,
                      le:5.1608843994140625e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.2058338165283203e+01,
                      le:4.6434246826171875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.7095043182373047e+01,
                      le:9.0956253051757812e+01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.8263891220092773e+01,
                      le:2.6925241088867188e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5427779541015625e+03,
                      le:1.6571966552734375e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5022579345703125e+03,
                      le:1.2278037071228027e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5011481933593750e+03,
                      le:9.6351402282714844e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.3570201110839844e+02,
                      le:1.0662813568115234e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.1722036743164062e+02,
                      le:2.5990734863281250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.1613320922851562e+02,
                      le:4.2466485595703125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9.1197883605957031e+01,
                      le:6.6915184259414673e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.6603713989257812e+01,
                      le:2.4635000610351562e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.9472145080566406e+01,
                      le:2.0408027648925781e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.6188060760498047e+01,
                      le:5.8871643066406250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.1279289245605469e+01,
                      le:2.6340353393554688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.7182319641113281e+01,
                      le:5.7537152099609375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.0519992675781250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5713376464843750e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4463715820312500e+03,
                      le:2.0944558715820312e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.1963959960937500e+03,
                      le:4.3637384033203125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7627460937500000e+03,
                      le:5.0970880126953125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.2129986572265625e+02,
                      le:4.9458728027343750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.7767706298828125e+02,
                      le:6.9763595581054688e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3661152648925781e+02,
                      le:4.5585021972656250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.7270271301269531e+01,
                      le:4.7237786865234375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:8.3239959716796875e+01,
                      le:4.6358135986328125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.0343072509765625e+02,
                      le:4.6682266235351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.2219013214111328e+01,
                      le:2.2551351928710938e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.3099643707275391e+01,
                      le:3.4410357666015625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.7336999511718750e+02,
                      le:3.0000878906250000e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.7546398162841797e+01,
                      le:4.9126898193359375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.7799559020996094e+02,
                      le:4.5506829833984375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.7529589843750000e+02,
                      le:9.2797375488281250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.4164039611816406e+01,
                      le:7.8027725219726562e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.5431381225585938e+01,
                      le:7.7703125000000000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.0525260925292969e+01,
                      le:2.4255177307128906e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.4009387969970703e+01,
                      le:1.1066530644893646e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.4383377075195312e+01,
                      le:4.2568317055702209e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.0036430358886719e+01,
                      le:1.4604252576828003e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4304171142578125e+03,
                      le:2.7019686889648438e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4714768066406250e+03,
                      le:2.6465045166015625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4558497314453125e+03,
                      le:5.2762249755859375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4468001708984375e+03,
                      le:1.8673880004882812e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.7786705017089844e+01,
                      le:6.9365028381347656e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.1621204376220703e+01,
                      le:3.1225796508789062e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5720649719238281e+01,
                      le:2.9259207153320312e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1104294586181641e+02,
                      le:4.2700531005859375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.6623186035156250e+03,
                      le:4.0551452636718750e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0487995605468750e+03,
                      le:4.1658648681640625e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.7102441406250000e+02,
                      le:3.1347579956054688e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5425186157226562e+02,
                      le:2.8134374618530273e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3462136840820312e+02,
                      le:4.8084619140625000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.5686706542968750e+01,
                      le:4.7150790405273438e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.5403173828125000e+03,
                      le:7.3799285888671875e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9872751464843750e+03,
                      le:1.4180987548828125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8157347412109375e+03,
                      le:5.7721868896484375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.6468315429687500e+03,
                      le:2.7542663574218750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.5063282470703125e+03,
                      le:4.3857595825195312e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4591859130859375e+03,
                      le:4.1188201904296875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.6660469055175781e+01,
                      le:4.1529913330078125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.0676399230957031e+01,
                      le:8.6334538459777832e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9752313613891602e+01,
                      le:4.1317184448242188e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.6944732666015625e+01,
                      le:4.8788690185546875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.0462932586669922e+01,
                      le:3.7800213694572449e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.0902969360351562e+01,
                      le:4.8604760742187500e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.3272937774658203e+01,
                      le:4.5660162353515625e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.6552558898925781e+01,
                      le:2.8879193115234375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7691516113281250e+02,
                      le:5.5616064453125000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1240966796875000e+02,
                      le:3.6351597309112549e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0471988677978516e+02,
                      le:3.2311273193359375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5166254882812500e+03,
                      le:3.8089492797851562e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.9821334838867188e+02,
                      le:2.4739883422851562e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.8678399658203125e+02,
                      le:3.3366842651367188e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.5649734497070312e+01,
                      le:4.9293389916419983e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.7665695190429688e+01,
                      le:1.9048258662223816e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.0919555664062500e+01,
                      le:2.1286119079589844e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.7363629150390625e+02,
                      le:3.6717718505859375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.4712226867675781e+02,
                      le:3.2555859375000000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.0785900878906250e+02,
                      le:4.1436651611328125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.5945404052734375e+01,
                      le:4.0873236083984375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.0634246826171875e+01,
                      le:4.1612030029296875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.0332912445068359e+01,
                      le:1.1644780731201172e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.3931545257568359e+01,
                      le:7.1207153320312500e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.4699249267578125e+01,
                      le:3.3005651855468750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6070031738281250e+03,
                      le:4.7049240112304688e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.4961328125000000e+03,
                      le:2.1737716674804688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5361242675781250e+03,
                      le:2.6587500000000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.1311381530761719e+02,
                      le:5.3003405761718750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.0433807373046875e+01,
                      le:9.0591561794281006e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8055075073242188e+02,
                      le:3.5442929077148438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4738920898437500e+03,
                      le:1.6008219122886658e-01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5616229248046875e+03,
                      le:1.8230731201171875e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.6293804931640625e+02,
                      le:4.5560900878906250e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.4866931152343750e+02,
                      le:1.3286001586914062e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6381529235839844e+02,
                      le:1.2131996154785156e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4799183654785156e+02,
                      le:4.5349353027343750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.6376258850097656e+01,
                      le:4.4275979614257812e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.3421804428100586e+01,
                      le:1.0142742919921875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.5465097045898438e+02,
                      le:7.8311437988281250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5249591064453125e+02,
                      le:5.0900001525878906e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.1322353363037109e+01,
                      le:6.9837265014648438e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.1345954895019531e+01,
                      le:3.5936291503906250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.8488765716552734e+01,
                      le:5.9545007324218750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1871767578125000e+03,
                      le:2.6488079833984375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.7407279052734375e+03,
                      le:2.9227928161621094e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0671331787109375e+03,
                      le:3.0143585205078125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0926734619140625e+03,
                      le:4.3829071044921875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3844233398437500e+03,
                      le:1.2251053619384766e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.4364049072265625e+03,
                      le:3.7192095947265625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0087752685546875e+03,
                      le:2.0312344360351562e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.1582806396484375e+02,
                      le:1.8693200683593750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.0449230957031250e+02,
                      le:2.1812753295898438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.6097131347656250e+02,
                      le:1.4965715026855469e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4065879821777344e+02,
                      le:5.6357934570312500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4857926940917969e+02,
                      le:4.6969201660156250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.7939216613769531e+01,
                      le:3.5905490112304688e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3983120727539062e+02,
                      le:4.2118817138671875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.4161510467529297e+01,
                      le:1.0468431091308594e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2061967849731445e+01,
                      le:1.0762258911132812e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.3015472412109375e+01,
                      le:1.3982707214355469e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2180749511718750e+03,
                      le:3.4764060974121094e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.4397872924804688e+02,
                      le:4.9333425903320312e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.5129632568359375e+02,
                      le:4.4241400146484375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5846271514892578e+01,
                      le:2.9694488525390625e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.5006881713867188e+02,
                      le:2.3109674072265625e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.4152630615234375e+02,
                      le:1.0468226623535156e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.8869258880615234e+01,
                      le:5.2579937744140625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.0305831909179688e+01,
                      le:4.7941531372070312e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.8893253326416016e+01,
                      le:1.6991325378417969e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.0728679656982422e+01,
                      le:3.0253387451171875e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.7182319641113281e+01,
                      le:6.4087359619140625e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1563940429687500e+03,
                      le:4.7858148193359375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1696506347656250e+03,
                      le:2.5258749389648438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1420596923828125e+03,
                      le:6.7164990234375000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3347856140136719e+02,
                      le:4.7018844604492188e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.0781661987304688e+01,
                      le:6.3845117187500000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.1182739257812500e+01,
                      le:4.0995312500000000e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5387788085937500e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.7426666259765625e+02,
                      le:1.4343014526367188e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5283212890625000e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0599716796875000e+03,
                      le:3.2896926879882812e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3457363281250000e+03,
                      le:3.1573403930664062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7577147216796875e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6314057617187500e+03,
                      le:1.2523823547363281e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0470449218750000e+03,
                      le:1.0986465454101562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.2543170928955078e+01,
                      le:5.7486076354980469e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.2884796142578125e+02,
                      le:6.7888221740722656e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.6033599853515625e+02,
                      le:4.1186926269531250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.6456237792968750e+02,
                      le:4.0708352661132812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.4031549072265625e+02,
                      le:2.0189860534667969e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6912463378906250e+02,
                      le:1.9749926757812500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.9414133071899414e+01,
                      le:2.6587500000000000e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.2888439941406250e+02,
                      le:6.5211108398437500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7763336181640625e+02,
                      le:4.3747387695312500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.3044046020507812e+02,
                      le:7.2500000000000000e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.8538607788085938e+02,
                      le:4.5887792968750000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.0350172042846680e+01,
                      le:1.3401983642578125e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.9496253967285156e+01,
                      le:4.3915518188476562e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.1571735382080078e+01,
                      le:3.6167636513710022e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.9924432373046875e+02,
                      le:7.0268103027343750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6989602661132812e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.6261575317382812e+02,
                      le:6.4233666992187500e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.8739093780517578e+01,
                      le:7.4414428710937500e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3315832519531250e+02,
                      le:4.6121362304687500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:8.6573646545410156e+01,
                      le:1.9453225708007812e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9.4957084655761719e+01,
                      le:4.1309173583984375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.5662788391113281e+01,
                      le:5.8846563100814819e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.1359508514404297e+01,
                      le:3.4728637337684631e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.7188085937500000e+03,
                      le:5.0517364501953125e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2227719726562500e+03,
                      le:8.1947250366210938e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1383913574218750e+03,
                      le:4.8889596557617188e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1378717041015625e+03,
                      le:-2.1899999618530273e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1152794189453125e+03,
                      le:5.0000002374872565e-04 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.7745089721679688e+02,
                      le:1.4919999694824219e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2909573364257812e+02,
                      le:4.5349353027343750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.4878894042968750e+02,
                      le:3.5051721191406250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.8767666625976562e+02,
                      le:5.2457824707031250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.2147392272949219e+01,
                      le:6.4505761718750000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.7777072906494141e+01,
                      le:7.4414428710937500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.3351745605468750e+02,
                      le:1.0711632728576660e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5956584167480469e+02,
                      le:1.3305957031250000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.9024467468261719e+01,
                      le:5.8476519584655762e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.8407970428466797e+01,
                      le:9.3447052001953125e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.3249179687500000e+03,
                      le:1.7954951477050781e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.7207855224609375e+02,
                      le:2.4404687881469727e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.9830384521484375e+03,
                      le:2.0918849182128906e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.7567780761718750e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7103955078125000e+03,
                      le:7.4180694580078125e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.2199440917968750e+03,
                      le:3.8021606445312500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.9577941894531250e+02,
                      le:4.1186926269531250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.5711083984375000e+02,
                      le:3.6257897949218750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.9473281860351562e+02,
                      le:3.5510485839843750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.0915997314453125e+02,
                      le:5.0449041748046875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0730041503906250e+02,
                      le:4.6277978515625000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.9895336151123047e+01,
                      le:2.7700781250000000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.0259454345703125e+02,
                      le:5.3643334960937500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.6276043701171875e+02,
                      le:4.6767663574218750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.7063331604003906e+01,
                      le:7.1628391742706299e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.8221111297607422e+01,
                      le:1.3419265747070312e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.1460689544677734e+01,
                      le:4.8764550781250000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1659152984619141e+01,
                      le:4.4243865966796875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.1814609527587891e+01,
                      le:2.3569644165039062e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.0229297637939453e+01,
                      le:1.8527642822265625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.4232879638671875e+02,
                      le:6.6638745117187500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.6701263427734375e+01,
                      le:4.8670886230468750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5531776428222656e+01,
                      le:6.9438827037811279e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4911746978759766e+01,
                      le:7.0315466308593750e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.1782375335693359e+01,
                      le:4.7636230468750000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.3145908355712891e+01,
                      le:2.1970314025878906e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.5010124206542969e+01,
                      le:4.2824518680572510e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.4335487365722656e+01,
                      le:1.8970022583007812e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.2991291046142578e+01,
                      le:9.1653015136718750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.5459922790527344e+01,
                      le:8.4020336914062500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.6686582031250000e+03,
                      le:4.0727775573730469e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0718902587890625e+03,
                      le:6.0127954101562500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.5004772949218750e+02,
                      le:7.2073638439178467e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.1090599060058594e+02,
                      le:1.3953692626953125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.6768064880371094e+02,
                      le:2.6920312881469727e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4810572814941406e+02,
                      le:-2.1899999618530273e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.1216941833496094e+01,
                      le:5.9259411621093750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.7274391174316406e+01,
                      le:7.3500000000000000e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3063283691406250e+03,
                      le:1.6070486450195312e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5632900390625000e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.7975212402343750e+03,
                      le:3.3942483520507812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.7729443359375000e+02,
                      le:2.3198765563964844e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2353051757812500e+03,
                      le:4.3225363159179688e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7294888916015625e+03,
                      le:4.7859783935546875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7201843261718750e+03,
                      le:5.6269023895263672e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8550604248046875e+03,
                      le:2.4214591979980469e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.0588415527343750e+02,
                      le:5.7721417236328125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.1953030395507812e+02,
                      le:2.7055377197265625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.5335437011718750e+02,
                      le:4.9644142389297485e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6280627441406250e+02,
                      le:5.1475872802734375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.3424911499023438e+01,
                      le:4.6198986816406250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.8029975891113281e+01,
                      le:4.8122290039062500e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1587364959716797e+02,
                      le:2.8034979248046875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.8635444641113281e+01,
                      le:4.8631231689453125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.7068679809570312e+01,
                      le:2.9084649658203125e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.8874782562255859e+01,
                      le:-2.5321874618530273e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.5761474609375000e+01,
                      le:4.6118780517578125e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.9297599792480469e+01,
                      le:3.2746429443359375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.9496192932128906e+01,
                      le:2.9579089355468750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.2394805908203125e+01,
                      le:5.1280297851562500e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.1416137695312500e+02,
                      le:7.1535937500000000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.6071701049804688e+01,
                      le:9.4281013488769531e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.3906867980957031e+01,
                      le:1.1823414611816406e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.6120891571044922e+01,
                      le:2.4255177307128906e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.8154727935791016e+01,
                      le:1.1107602715492249e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.0836456298828125e+01,
                      le:9.4481652975082397e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6489636230468750e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.7330609130859375e+02,
                      le:3.2827401733398438e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.4495170898437500e+03,
                      le:2.0914970397949219e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.2471525878906250e+03,
                      le:2.0633499145507812e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1192097167968750e+03,
                      le:4.5612103271484375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7407873535156250e+03,
                      le:3.6933612060546875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1191812744140625e+03,
                      le:1.4666406250000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.6241203308105469e+01,
                      le:2.4299530029296875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1812777099609375e+03,
                      le:4.7694467163085938e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.1483880615234375e+02,
                      le:6.4924572753906250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.1862268066406250e+02,
                      le:4.6924987792968750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.9047000885009766e+01,
                      le:2.8727075195312500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.0215347290039062e+01,
                      le:2.8622985839843750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1747517395019531e+02,
                      le:4.6031307983398438e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.8763908386230469e+01,
                      le:7.7592360973358154e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1559909667968750e+03,
                      le:1.7083280944824219e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.2821435546875000e+02,
                      le:-2.2031250000000000e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.9907405090332031e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.9410270690917969e+02,
                      le:8.5462701320648193e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.0548690795898438e+01,
                      le:2.1568225860595703e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1555512428283691e+01,
                      le:1.0319779968261719e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4386535644531250e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3865286254882812e+02,
                      le:8.9687951660156250e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5846271514892578e+01,
                      le:4.8569982910156250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.0408837890625000e+02,
                      le:4.5605795288085938e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.9696697998046875e+02,
                      le:5.9861059570312500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7595599365234375e+02,
                      le:4.6367535400390625e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.1411636352539062e+01,
                      le:2.1839987182617188e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.8062870025634766e+01,
                      le:6.8059307861328125e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.7546398162841797e+01,
                      le:4.8675408935546875e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.6610601806640625e+02,
                      le:5.3112048339843750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.8524753570556641e+01,
                      le:5.2612262964248657e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.7000515136718750e+03,
                      le:4.0727775573730469e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1108111572265625e+03,
                      le:5.0000002374872565e-04 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6065124511718750e+02,
                      le:4.0356280517578125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2454188537597656e+02,
                      le:4.6341558837890625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1731039428710938e+02,
                      le:8.5296252441406250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.2748806762695312e+02,
                      le:4.6387069702148438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.0726690673828125e+02,
                      le:1.1747343444824219e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.4954970703125000e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.2649960937500000e+03,
                      le:1.9492282104492188e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.8365338134765625e+02,
                      le:7.1069831848144531e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.9620581054687500e+02,
                      le:9.8050048828125000e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.5364227294921875e+02,
                      le:3.1436260986328125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2931154785156250e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7755168457031250e+03,
                      le:2.4214591979980469e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7214393310546875e+03,
                      le:4.0534851074218750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.9584509277343750e+02,
                      le:4.8427108764648438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.1264453125000000e+02,
                      le:1.8284432983398438e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.7586956787109375e+02,
                      le:-2.2031250000000000e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0823297882080078e+02,
                      le:1.0186058044433594e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3122766113281250e+02,
                      le:6.8723278808593750e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.2649501800537109e+01,
                      le:6.7642272949218750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.9235385894775391e+01,
                      le:4.5849334716796875e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2486292266845703e+02,
                      le:2.8730917358398438e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.1543443298339844e+02,
                      le:7.8027725219726562e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.1674576568603516e+02,
                      le:3.1540930175781250e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.2344305419921875e+02,
                      le:2.4983428955078125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.6919122314453125e+02,
                      le:6.1614721679687500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.1982490539550781e+01,
                      le:6.6267779541015625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.3995674133300781e+01,
                      le:3.4640181064605713e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.4624397277832031e+01,
                      le:4.6094677734375000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.4668872833251953e+01,
                      le:4.2981649780273438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.3616653442382812e+01,
                      le:5.4805392026901245e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.5532352447509766e+01,
                      le:5.1741717529296875e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.1359508514404297e+01,
                      le:7.3904223632812500e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3396478271484375e+02,
                      le:2.8285971069335938e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3885522460937500e+02,
                      le:3.3747967529296875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1184602050781250e+03,
                      le:1.8443905639648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5735998535156250e+03,
                      le:3.6868130493164062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5493402099609375e+03,
                      le:3.5816035270690918e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.7971219482421875e+03,
                      le:3.0374914550781250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2608422851562500e+03,
                      le:4.3658554077148438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5608558349609375e+03,
                      le:3.9594952392578125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3731117248535156e+02,
                      le:3.4106353759765625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.5242944335937500e+02,
                      le:4.8188323974609375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.5086065673828125e+02,
                      le:4.6095132446289062e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1259655761718750e+02,
                      le:4.5739794921875000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.6526107788085938e+01,
                      le:2.7003082275390625e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.8201602935791016e+01,
                      le:5.7591516113281250e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.0395214843750000e+02,
                      le:5.2256793212890625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.1131285095214844e+02,
                      le:5.2868054199218750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.6497611999511719e+02,
                      le:4.5747509765625000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.0232814025878906e+02,
                      le:5.3928828239440918e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.3385391235351562e+01,
                      le:6.7286223173141479e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.1149276733398438e+01,
                      le:1.0081090545654297e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.3946571350097656e+01,
                      le:8.8760316371917725e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.8451786041259766e+01,
                      le:4.7293557739257812e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4555439758300781e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4017381286621094e+02,
                      le:7.5841577148437500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.5335357666015625e+01,
                      le:9.4315483093261719e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.2662460327148438e+01,
                      le:6.5518688964843750e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.0355251312255859e+01,
                      le:6.7429577636718750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.0321777343750000e+01,
                      le:6.7776110839843750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.0974067687988281e+01,
                      le:4.3897110223770142e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.2642852783203125e+01,
                      le:7.9988967895507812e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5802762451171875e+03,
                      le:4.0853625488281250e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5391721191406250e+03,
                      le:1.3255088329315186e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5559892578125000e+03,
                      le:2.8212811279296875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6199171142578125e+03,
                      le:2.5722186279296875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.0184810638427734e+01,
                      le:6.9063234329223633e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.7681701660156250e+01,
                      le:4.3307641601562500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.7182319641113281e+01,
                      le:3.9000979614257812e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.9745002746582031e+01,
                      le:4.0541827392578125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.5568466186523438e+01,
                      le:3.9295410156250000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.3268728027343750e+03,
                      le:1.8273124694824219e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5285786132812500e+03,
                      le:3.6868130493164062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6050673828125000e+03,
                      le:2.0773815917968750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.4891341552734375e+03,
                      le:3.6532781982421875e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.2409008789062500e+03,
                      le:4.1671514892578125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6216761474609375e+03,
                      le:3.9459484863281250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4881369018554688e+02,
                      le:2.4826083374023438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.2771949005126953e+02,
                      le:2.7806207275390625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5989823913574219e+02,
                      le:3.3128799438476562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5179041748046875e+03,
                      le:4.2000784301757812e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8175765991210938e+01,
                      le:2.3863012695312500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.0718066406250000e+02,
                      le:4.9458728027343750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.4360205078125000e+02,
                      le:4.6555465698242188e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.4546279907226562e+01,
                      le:4.7959121704101562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.0043623352050781e+02,
                      le:2.5541375732421875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.8201602935791016e+01,
                      le:9.4195640087127686e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.9028266906738281e+01,
                      le:1.0527980804443359e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.9646200180053711e+01,
                      le:2.1406335449218750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.0226849365234375e+02,
                      le:2.8348529052734375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.4518928527832031e+01,
                      le:3.4058923339843750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7876480102539062e+02,
                      le:5.2193835449218750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.7282482147216797e+01,
                      le:4.7630676269531250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.7286491394042969e+02,
                      le:7.1994781494140625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2068312072753906e+02,
                      le:-9.4932815551757812e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.8237297058105469e+01,
                      le:6.6514868164062500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.9667022705078125e+01,
                      le:2.2175886535644531e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.0667606353759766e+01,
                      le:1.4694912719726562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.0968189239501953e+01,
                      le:7.0524951171875000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7888620605468750e+03,
                      le:4.2083074951171875e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.7554447021484375e+03,
                      le:2.4249990844726562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.7524100341796875e+03,
                      le:1.3255088329315186e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7648195800781250e+03,
                      le:2.9084686279296875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.9014987945556641e+01,
                      le:6.5810108184814453e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0444287872314453e+02,
                      le:2.9495013427734375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.9382942199707031e+01,
                      le:3.4609478759765625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.5088512420654297e+01,
                      le:4.0029312133789062e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.6742868652343750e+03,
                      le:8.1947250366210938e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1238411865234375e+03,
                      le:6.0127954101562500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0263740234375000e+03,
                      le:3.1228051757812500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.6964093017578125e+02,
                      le:4.6343228149414062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3946034240722656e+02,
                      le:6.6834240722656250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5097763061523438e+02,
                      le:5.0275001525878906e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3757746887207031e+02,
                      le:6.0308709716796875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3608750000000000e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1815964355468750e+03,
                      le:4.1671514892578125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2179445800781250e+03,
                      le:2.7767175292968750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.8218808593750000e+03,
                      le:3.3366842651367188e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1978045654296875e+03,
                      le:1.9816642761230469e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.9100665283203125e+02,
                      le:4.7719924926757812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.5619085693359375e+02,
                      le:2.3561389160156250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.3315365600585938e+02,
                      le:1.6571966552734375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.9965786743164062e+02,
                      le:4.1699035644531250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.7432701110839844e+01,
                      le:4.1063470458984375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.9316809082031250e+02,
                      le:6.2245825195312500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.6171441650390625e+02,
                      le:6.0965435791015625e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2983395385742188e+02,
                      le:4.9623382568359375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.0497949218750000e+02,
                      le:4.6121362304687500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.6750679016113281e+01,
                      le:1.9802760314941406e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.8998489379882812e+01,
                      le:4.9458728027343750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.6481803894042969e+01,
                      le:4.5542852783203125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9014987945556641e+01,
                      le:4.5039837646484375e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:9.9294296264648438e+01,
                      le:2.2845286130905151e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.2383298873901367e+01,
                      le:7.0402514648437500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1116632461547852e+01,
                      le:-3.3437500000000000e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.3631530761718750e+01,
                      le:3.1182397460937500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.8457862854003906e+01,
                      le:1.3198570251464844e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.3631530761718750e+01,
                      le:3.6351597309112549e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5108947753906250e+01,
                      le:9.6603735351562500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.7448930664062500e+03,
                      le:4.0727775573730469e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1784986572265625e+03,
                      le:1.4024546813964844e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8870129394531250e+02,
                      le:6.7095489501953125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.6909530639648438e+01,
                      le:4.6453176879882812e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.6680821228027344e+02,
                      le:4.8882958984375000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.8943649291992188e+01,
                      le:-6.6234359741210938e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.3133235931396484e+01,
                      le:3.8014591217041016e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.4879375000000000e+03,
                      le:7.4221351623535156e+01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0386403808593750e+03,
                      le:1.4407795715332031e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9601156005859375e+03,
                      le:3.7438336181640625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.4582983398437500e+03,
                      le:9.8127227783203125e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0404906005859375e+03,
                      le:4.0631457519531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.3873309326171875e+02,
                      le:4.4690624237060547e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.0868945312500000e+02,
                      le:2.6788510131835938e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.3517724609375000e+02,
                      le:1.6546569824218750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.2157452392578125e+02,
                      le:-1.1904687881469727e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.1657524108886719e+01,
                      le:9.4064086675643921e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.7194456100463867e+01,
                      le:-6.3375000000000000e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.2002511024475098e+01,
                      le:1.4434181213378906e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.0549359130859375e+02,
                      le:9.1944611072540283e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.9157983398437500e+02,
                      le:6.8763476562500000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.2169925689697266e+01,
                      le:4.5126690673828125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3267898559570312e+02,
                      le:-1.8337501525878906e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.8363605499267578e+01,
                      le:2.8730917358398438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.5587764739990234e+01,
                      le:4.6807910156250000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.7056365966796875e+01,
                      le:7.0891949462890625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.1664459991455078e+02,
                      le:3.1232982873916626e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0588098907470703e+02,
                      le:4.8670886230468750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0861169433593750e+02,
                      le:5.4180810546875000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.0790064239501953e+02,
                      le:6.3066333007812500e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5914650878906250e+03,
                      le:2.1355511474609375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3378299560546875e+03,
                      le:4.7709344482421875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3785858154296875e+03,
                      le:2.0703970336914062e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.3218841552734375e+03,
                      le:3.2585946655273438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0877290039062500e+03,
                      le:4.7013360595703125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0811734619140625e+03,
                      le:4.2500436305999756e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.5027087402343750e+02,
                      le:4.6992939710617065e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.6726660156250000e+02,
                      le:3.5054611206054688e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.3381088256835938e+01,
                      le:3.4063909912109375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.8651702880859375e+01,
                      le:9.6538436889648438e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.8787137985229492e+01,
                      le:4.4199838256835938e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.4022037506103516e+01,
                      le:2.7637072753906250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.9800308227539062e+01,
                      le:6.7708168029785156e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3978572082519531e+02,
                      le:4.5243017578125000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.7946636962890625e+02,
                      le:2.7767175292968750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.7036004638671875e+02,
                      le:4.2457135009765625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.7139587402343750e+02,
                      le:1.4740982651710510e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.6877029418945312e+02,
                      le:4.2013378906250000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.0478439331054688e+01,
                      le:3.9004595947265625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8151295471191406e+02,
                      le:3.2712500000000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.5002192382812500e+03,
                      le:1.6180810546875000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.0846960449218750e+02,
                      le:3.3465182495117188e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6838171386718750e+03,
                      le:3.1544250488281250e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1555067138671875e+03,
                      le:9.0546249389648438e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1337193603515625e+03,
                      le:1.3706382751464844e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.4227409362792969e+01,
                      le:2.5601330566406250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.3069699707031250e+03,
                      le:9.4210205078125000e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1375480957031250e+03,
                      le:6.0127954101562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0680650634765625e+03,
                      le:5.7808178710937500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.2707234954833984e+02,
                      le:4.6359399414062500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0879929351806641e+02,
                      le:4.6387069702148438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.6980255126953125e+01,
                      le:6.3578356933593750e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.3731292724609375e+01,
                      le:4.6688888549804688e+01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.0672373046875000e+03,
                      le:4.3854235839843750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.9980908203125000e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.3749218750000000e+02,
                      le:3.9928302001953125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.3442443847656250e+02,
                      le:2.0840005493164062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7012094726562500e+03,
                      le:1.5182698059082031e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1438303222656250e+03,
                      le:3.3720314025878906e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.1323393554687500e+03,
                      le:1.3930575561523438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1976239776611328e+02,
                      le:3.0934582519531250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.8717980957031250e+02,
                      le:4.7859783935546875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.9126055908203125e+02,
                      le:2.5843750000000000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.3960858154296875e+02,
                      le:5.8612109375000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3816375732421875e+02,
                      le:5.1557128906250000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.2223435974121094e+02,
                      le:5.1277868652343750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.1436802673339844e+02,
                      le:4.6094677734375000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.0859765625000000e+02,
                      le:6.0008056640625000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.1103192138671875e+02,
                      le:5.0242926025390625e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.1491455078125000e+01,
                      le:4.8529159545898438e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8212037658691406e+02,
                      le:5.3623187255859375e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5590213775634766e+01,
                      le:4.6841058349609375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.7945056152343750e+02,
                      le:1.1624364852905273e+00 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.0025096130371094e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.8777783203125000e+02,
                      le:2.8276354980468750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7984210205078125e+02,
                      le:5.7082489013671875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.5261829376220703e+01,
                      le:9.6592521667480469e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.3883434295654297e+01,
                      le:2.2645726013183594e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.0595678710937500e+03,
                      le:1.8526669311523438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.2227304687500000e+03,
                      le:1.6210919189453125e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3424301757812500e+03,
                      le:1.6441308593750000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2972607421875000e+03,
                      le:4.5349353027343750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.4423937988281250e+02,
                      le:4.6406994628906250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.5286871337890625e+02,
                      le:2.4620167541503906e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.5487750244140625e+02,
                      le:4.6648187255859375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1389035034179688e+02,
                      le:6.2704754638671875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.4873608398437500e+02,
                      le:1.3068750381469727e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6325132751464844e+02,
                      le:5.7018536376953125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1477554321289062e+02,
                      le:3.6611455678939819e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0648847198486328e+02,
                      le:7.9574548339843750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.2296485900878906e+01,
                      le:-1.0300468444824219e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8676520996093750e+03,
                      le:3.6888882446289062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.6906695556640625e+02,
                      le:8.9293360710144043e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.2015039062500000e+02,
                      le:1.5383621215820312e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.3052941894531250e+02,
                      le:3.1355871582031250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.9313952636718750e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6051352539062500e+03,
                      le:3.9895422363281250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.8047169494628906e+02,
                      le:2.7761123657226562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6529138183593750e+02,
                      le:7.3038130998611450e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6115643310546875e+02,
                      le:2.9062933349609375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6705333709716797e+01,
                      le:2.7486520385742188e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.2406018066406250e+02,
                      le:5.8520422363281250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.1910565185546875e+02,
                      le:8.4382116794586182e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.8114422607421875e+02,
                      le:-2.0889060974121094e+01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.5662080764770508e+01,
                      le:4.7192883300781250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.7627102661132812e+02,
                      le:4.6306848144531250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2203448486328125e+02,
                      le:1.2940625190734863e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.7597785949707031e+01,
                      le:4.8035003662109375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.9253379821777344e+01,
                      le:2.2804180908203125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.2143333435058594e+01,
                      le:6.6157885742187500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.9989624023437500e+01,
                      le:6.4087359619140625e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.2264369964599609e+01,
                      le:1.3096061706542969e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.8169944763183594e+01,
                      le:4.9041979980468750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.1927049636840820e+01,
                      le:7.1554797363281250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4600294189453125e+03,
                      le:2.6464651489257812e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4049511718750000e+03,
                      le:4.1439196777343750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4176988525390625e+03,
                      le:1.6571966552734375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3545067138671875e+03,
                      le:9.0341681241989136e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.3269294738769531e+01,
                      le:1.3520709228515625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.7003677368164062e+01,
                      le:3.8655621337890625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.4132575988769531e+01,
                      le:2.5514013671875000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.0343845367431641e+01,
                      le:3.4066561889648438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.1327036132812500e+03,
                      le:1.8444546508789062e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5637067871093750e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4893614501953125e+03,
                      le:4.6211349964141846e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.8237396240234375e+02,
                      le:2.2406398010253906e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.8397906494140625e+02,
                      le:2.8379901123046875e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2566363525390625e+03,
                      le:2.0795420837402344e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.3164243164062500e+03,
                      le:4.6804937744140625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8387487792968750e+03,
                      le:8.1796875000000000e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3492231750488281e+02,
                      le:-3.3325000762939453e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4413378906250000e+02,
                      le:4.5058782958984375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.8564404296875000e+03,
                      le:1.0396556854248047e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8057617187500000e+03,
                      le:3.3532814025878906e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.7481302261352539e+01,
                      le:1.9287149047851562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.8040686035156250e+03,
                      le:4.5253729248046875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.7939216613769531e+01,
                      le:4.5040185546875000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.5851556396484375e+02,
                      le:4.9440029907226562e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.4765264892578125e+02,
                      le:3.9569812011718750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9.0076690673828125e+02,
                      le:4.1566204833984375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2063812255859375e+01,
                      le:4.8094519042968750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2172381591796875e+02,
                      le:3.1182397460937500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1973914337158203e+02,
                      le:2.9560891723632812e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2297050476074219e+02,
                      le:7.9574548339843750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.9534973144531250e+01,
                      le:8.5462701320648193e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.4036315917968750e+01,
                      le:9.0832305908203125e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.8154727935791016e+01,
                      le:9.3494274902343750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.8028808593750000e+01,
                      le:7.9833312988281250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.4269725799560547e+01,
                      le:8.0269134044647217e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4456674804687500e+03,
                      le:2.7019686889648438e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5538149414062500e+03,
                      le:2.6464657592773438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4965847167968750e+03,
                      le:5.7292669677734375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5012218017578125e+03,
                      le:5.7278118896484375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.0699096679687500e+01,
                      le:4.1266207885742188e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.0630798339843750e+03,
                      le:1.8525640869140625e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4638093261718750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.6421239013671875e+03,
                      le:8.8320892333984375e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3038359375000000e+03,
                      le:1.9958795166015625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0742595214843750e+03,
                      le:3.0084747314453125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.5415075683593750e+02,
                      le:4.5376564025878906e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.4803582763671875e+02,
                      le:6.7000903320312500e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4748661804199219e+02,
                      le:3.8014591217041016e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1236417388916016e+02,
                      le:-4.8449996948242188e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.3842868804931641e+01,
                      le:4.3256210327148438e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.5694393157958984e+01,
                      le:1.0762258911132812e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.1788861083984375e+02,
                      le:4.5617633056640625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.4997900390625000e+02,
                      le:6.8031225585937500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.1158874511718750e+02,
                      le:7.5378875732421875e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.4987213134765625e+01,
                      le:4.8398089599609375e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.8314062500000000e+02,
                      le:3.4824810791015625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.9806817626953125e+02,
                      le:1.6084896850585938e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.8503649902343750e+02,
                      le:3.0114657592773438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.7679928588867188e+02,
                      le:4.1832992553710938e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3187365722656250e+02,
                      le:4.3036816406250000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.3504083251953125e+02,
                      le:6.1132299900054932e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.2549914550781250e+02,
                      le:4.3637384033203125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.7245532226562500e+02,
                      le:2.8558428955078125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.0581315612792969e+02,
                      le:1.2878125190734863e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.8913925170898438e+02,
                      le:9.3217643737792969e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.1834117889404297e+01,
                      le:4.5981829833984375e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.8475184631347656e+02,
                      le:8.2323825359344482e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.2021495819091797e+01,
                      le:4.5022552490234375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.5395877838134766e+01,
                      le:7.1366198730468750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8767629623413086e+01,
                      le:4.2785942077636719e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.6762280273437500e+02,
                      le:4.6933883666992188e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.3787214660644531e+02,
                      le:6.6637255859375000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.1116632461547852e+01,
                      le:6.7954784631729126e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.7650881958007812e+02,
                      le:5.5339061737060547e+01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.6051034545898438e+02,
                      le:3.0621264648437500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.4496378898620605e+01,
                      le:6.0008056640625000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.3759654998779297e+01,
                      le:1.0107186889648438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5224448242187500e+03,
                      le:4.1915246582031250e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4885698242187500e+03,
                      le:1.9461819458007812e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.1705691528320312e+02,
                      le:2.6368106079101562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.0762576293945312e+02,
                      le:4.3144995117187500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.9125427246093750e+02,
                      le:3.1642956542968750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.4123935699462891e+01,
                      le:2.8034979248046875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0489295959472656e+02,
                      le:4.0030728149414062e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.5069465637207031e+01,
                      le:2.5251272583007812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.2408635253906250e+03,
                      le:1.8443905639648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4929179687500000e+03,
                      le:1.7792846679687500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.1515842285156250e+03,
                      le:2.1539447021484375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.7073958740234375e+03,
                      le:2.5226283264160156e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.4164731445312500e+03,
                      le:4.4719793701171875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2263428955078125e+03,
                      le:4.7928482055664062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.7216906738281250e+02,
                      le:6.3905029296875000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.1754333496093750e+01,
                      le:6.6264025878906250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.9576789855957031e+01,
                      le:4.6275488281250000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0229575805664062e+03,
                      le:-9.5921878814697266e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6040043640136719e+02,
                      le:5.7808691406250000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5096778869628906e+02,
                      le:6.1132226562500000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.1013008117675781e+01,
                      le:7.8027725219726562e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8175765991210938e+01,
                      le:1.6991325378417969e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.6178245544433594e+01,
                      le:4.6301448345184326e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.9212005615234375e+01,
                      le:6.5560144042968750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9.2916326904296875e+02,
                      le:9.2666697502136230e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9.2453881835937500e+02,
                      le:4.1566204833984375e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.9107897949218750e+02,
                      le:1.2554543018341064e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.9071118164062500e+02,
                      le:4.2613592529296875e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.6845123291015625e+01,
                      le:5.8520422363281250e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6530983886718750e+03,
                      le:2.5722094726562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.6546230468750000e+03,
                      le:1.1105180978775024e+00 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6409426269531250e+03,
                      le:5.7292669677734375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.6384201660156250e+03,
                      le:3.5315646362304688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.3373730468750000e+02,
                      le:3.9260440063476562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.5071020507812500e+02,
                      le:2.0915289306640625e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.4310852050781250e+01,
                      le:3.0187411499023438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6349440917968750e+03,
                      le:1.0993762969970703e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9718254394531250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.6634433593750000e+03,
                      le:3.6899307250976562e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.5275084228515625e+03,
                      le:1.6538487243652344e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6018052978515625e+03,
                      le:1.4029089355468750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.0154302978515625e+02,
                      le:1.3068750381469727e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8679547119140625e+02,
                      le:7.8193920898437500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2002326965332031e+02,
                      le:4.3897110223770142e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2946693420410156e+02,
                      le:4.4952343750000000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.8385932922363281e+01,
                      le:-1.0166719055175781e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.3325828552246094e+01,
                      le:9.8465466308593750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.3872268676757812e+01,
                      le:6.9837265014648438e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.1192730712890625e+02,
                      le:4.6434161376953125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.2551605224609375e+01,
                      le:4.2746600341796875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6252227783203125e+03,
                      le:3.5132812500000000e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.4170062255859375e+02,
                      le:6.1355407714843750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.8762124633789062e+02,
                      le:2.4503172302246094e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.0131950378417969e+01,
                      le:4.3121578979492188e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.1054718017578125e+02,
                      le:8.0163651704788208e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.2195117950439453e+01,
                      le:4.5481723022460938e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.5802070617675781e+01,
                      le:1.8602215576171875e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.3006465911865234e+01,
                      le:3.2953265380859375e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.8051811218261719e+01,
                      le:4.9382492065429688e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.4488281250000000e+01,
                      le:4.6031307983398438e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.7203826904296875e+01,
                      le:5.3541612625122070e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.6247131347656250e+01,
                      le:1.3099066913127899e-01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.4491906738281250e+03,
                      le:5.3914062500000000e+01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6680760192871094e+02,
                      le:4.5262316894531250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.5068473815917969e+01,
                      le:4.5910339355468750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4602965087890625e+03,
                      le:4.5981362915039062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.2266410827636719e+01,
                      le:4.4317034912109375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.6058662109375000e+03,
                      le:2.8374688720703125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6287094726562500e+03,
                      le:2.0915289306640625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5900667724609375e+03,
                      le:9.6725242614746094e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.4557064819335938e+02,
                      le:1.1638364410400391e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.8050086975097656e+01,
                      le:3.8850079345703125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.1036026000976562e+01,
                      le:3.7674243164062500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3761810302734375e+02,
                      le:4.3002871704101562e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.0998020019531250e+03,
                      le:1.8443905639648438e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.5322473144531250e+03,
                      le:7.3799285888671875e+01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9555474853515625e+03,
                      le:1.4180987548828125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.8792108154296875e+03,
                      le:3.7180184936523438e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4045516357421875e+03,
                      le:2.1771675109863281e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.8781170654296875e+02,
                      le:4.1389019775390625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.2094854736328125e+02,
                      le:3.8694766235351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.2511932373046875e+02,
                      le:7.0609378814697266e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4325587463378906e+02,
                      le:4.8084619140625000e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.7286106109619141e+01,
                      le:1.8900322914123535e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.5604175567626953e+01,
                      le:4.5123898315429688e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1571735382080078e+01,
                      le:4.6157543945312500e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4372770690917969e+02,
                      le:5.0367796421051025e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.2259303283691406e+02,
                      le:7.9574548339843750e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.8519459533691406e+02,
                      le:6.3710314941406250e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.4897468566894531e+01,
                      le:3.8014591217041016e+01 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.0754131317138672e+01,
                      le:4.8459289550781250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.4163612365722656e+01,
                      le:-2.9973436355590820e+01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.0290643310546875e+02,
                      le:4.4719793701171875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0800861358642578e+02,
                      le:5.8359973144531250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.6737365722656250e+02,
                      le:6.1802246093750000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.0665962219238281e+01,
                      le:9.2453010559082031e+01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.4099052429199219e+01,
                      le:4.5863006591796875e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.2649396972656250e+03,
                      le:4.8389151000976562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3003317871093750e+03,
                      le:2.0712414550781250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5424683837890625e+03,
                      le:3.6995037841796875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3869519042968750e+03,
                      le:5.1349395751953125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5394177246093750e+03,
                      le:4.2083074951171875e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5056379394531250e+03,
                      le:1.9461819458007812e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.2391558837890625e+02,
                      le:2.6370101928710938e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.0807315826416016e+01,
                      le:1.0662813568115234e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.7600131988525391e+01,
                      le:1.4555839538574219e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.4987213134765625e+01,
                      le:2.7936041259765625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0035806274414062e+02,
                      le:4.0541827392578125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.9828636169433594e+01,
                      le:3.4609478759765625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.4686489105224609e+01,
                      le:2.6587500000000000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.3946571350097656e+01,
                      le:4.6309472656250000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
