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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.6210395507812500e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.3883624267578125e+02,
                      le:1.4389318847656250e+02 }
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
                  - { var:5, quality:3.0010727539062500e+03,
                      le:1.8015156555175781e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3841665039062500e+03,
                      le:4.5901080322265625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.9085024414062500e+03,
                      le:2.9700469970703125e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.9927099609375000e+02,
                      le:7.3146522521972656e+01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.6806751251220703e+01,
                      le:2.7513439941406250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.4861589431762695e+01,
                      le:1.5065172314643860e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.9276770019531250e+02,
                      le:4.7923852539062500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.8421563720703125e+02,
                      le:3.3682354736328125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0151458740234375e+01,
                      le:3.6522991943359375e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.7006668701171875e+03,
                      le:2.2004379272460938e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.5241149902343750e+02,
                      le:3.4279840087890625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.1362781524658203e+01,
                      le:3.6119543457031250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7316705703735352e+01,
                      le:1.8868615722656250e+02 }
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
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4081558837890625e+03,
                      le:3.7352691650390625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0932475585937500e+03,
                      le:3.1253726196289062e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.4039849853515625e+02,
                      le:4.8830346679687500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.1048626708984375e+02,
                      le:4.1384088134765625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.7956881713867188e+02,
                      le:3.1702609252929688e+02 }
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
                  - { var:0, quality:9.7481018066406250e+01,
                      le:4.7472808837890625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.6570251464843750e+02,
                      le:4.6656658935546875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.0323410034179688e+01,
                      le:4.3617608642578125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.7136962890625000e+02,
                      le:5.3538714599609375e+02 }
            -
               depth: 4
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
                  - { var:0, quality:1.6828455810546875e+03,
                      le:2.2535836791992188e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.2862290039062500e+03,
                      le:2.4249598693847656e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2867322998046875e+03,
                      le:1.2305392456054688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.7104064941406250e+02,
                      le:2.8540780639648438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.4123935699462891e+01,
                      le:6.1107464599609375e+02 }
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
                  - { var:6, quality:4.8908212280273438e+02,
                      le:3.7304632568359375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1001251220703125e+02,
                      le:3.8645074462890625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.9136105346679688e+02,
                      le:1.3165066528320312e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.5364694213867188e+02,
                      le:7.8542947769165039e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:8.1937347412109375e+01,
                      le:2.8968469238281250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.1116632461547852e+01,
                      le:3.9678854370117188e+02 }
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
                  - { var:8, quality:9.4084098815917969e+01,
                      le:3.9179681396484375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.9095527648925781e+01,
                      le:2.6503417968750000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.9887179565429688e+02,
                      le:4.2423805594444275e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.0953134155273438e+02,
                      le:6.2819561767578125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.4914001464843750e+02,
                      le:2.3978280639648438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.8652751922607422e+01,
                      le:2.3548124694824219e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.7411621093750000e+01,
                      le:3.2590937614440918e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.8202880859375000e+01,
                      le:4.7767901611328125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.9086853027343750e+01,
                      le:7.3090887451171875e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.2172409057617188e+01,
                      le:2.2958219909667969e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.5371967773437500e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.9408264160156250e+02,
                      le:1.4434317016601562e+02 }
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
                  - { var:5, quality:3.0668898925781250e+03,
                      le:1.7971093750000000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4857978515625000e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.0390122070312500e+03,
                      le:3.7028070068359375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4492584228515625e+03,
                      le:2.1721820068359375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7934329833984375e+03,
                      le:1.0347597599029541e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7292518310546875e+03,
                      le:1.9287448120117188e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3520964355468750e+03,
                      le:4.1940872192382812e+02 }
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
                  - { var:3, quality:3.9635061645507812e+02,
                      le:2.1432712674140930e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.3915924072265625e+01,
                      le:4.4599243164062500e+02 }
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
                  - { var:8, quality:4.6530935668945312e+02,
                      le:5.2210614013671875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.2694650268554688e+02,
                      le:1.0084509277343750e+03 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.4174682617187500e+01,
                      le:1.3993905639648438e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.6683618164062500e+03,
                      le:2.7860156250000000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5633843994140625e+03,
                      le:3.9428686523437500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4387882080078125e+03,
                      le:4.4297137451171875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.7396966552734375e+02,
                      le:4.2500057983398438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.8797546386718750e+02,
                      le:3.7499746704101562e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.6252577209472656e+02,
                      le:2.2973950195312500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2122379302978516e+02,
                      le:2.4183905029296875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1154134368896484e+02,
                      le:2.7071514892578125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.5189483642578125e+01,
                      le:4.1798931884765625e+02 }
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
               splits:
                  - { var:9, quality:4.3292984008789062e+01,
                      le:2.9475009155273438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.3464061737060547e+01,
                      le:6.8746386718750000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.1887056350708008e+01,
                      le:1.9293438720703125e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.8992385864257812e+01,
                      le:7.0841656494140625e+02 }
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
                  - { var:4, quality:3.0678204345703125e+02,
                      le:4.0652972459793091e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.8664540100097656e+02,
                      le:2.9942343139648438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.2669124603271484e+01,
                      le:2.8149212646484375e+02 }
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
                  - { var:0, quality:1.7400433349609375e+02,
                      le:6.4048327636718750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.9622142791748047e+01,
                      le:7.8046752929687500e+02 }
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
                  - { var:7, quality:1.3834185791015625e+02,
                      le:4.8704803466796875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.1612973785400391e+02,
                      le:6.9063234329223633e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.7170913696289062e+01,
                      le:3.1591418457031250e+02 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.9248825073242188e+01,
                      le:8.2458436489105225e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.0355251312255859e+01,
                      le:3.0559533691406250e+02 }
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
                  - { var:8, quality:2.6324707031250000e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.9860974121093750e+02,
                      le:1.2186244201660156e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.9602569580078125e+02,
                      le:1.6103295898437500e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.5634044647216797e+01,
                      le:1.0754084587097168e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.8097609863281250e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.0715422363281250e+03,
                      le:3.4971874237060547e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.1483204345703125e+03,
                      le:4.5880908203125000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.2594897460937500e+02,
                      le:1.8749890136718750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.6138381958007812e+02,
                      le:3.7860766601562500e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.8123919677734375e+02,
                      le:6.3426745605468750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.7497373046875000e+03,
                      le:5.4132446289062500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2566727294921875e+03,
                      le:3.0084277343750000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.4752911376953125e+02,
                      le:4.1179704666137695e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.1327868652343750e+02,
                      le:1.5951626586914062e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.3610784912109375e+02,
                      le:3.9111734008789062e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.2693750000000000e+02,
                      le:1.6449844360351562e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.1196527099609375e+02,
                      le:1.0347597599029541e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.0677874755859375e+02,
                      le:5.3897235107421875e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.4626768798828125e+03,
                      le:8.8291227817535400e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.7016363525390625e+02,
                      le:2.6259927368164062e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.3583297729492188e+02,
                      le:2.0482418823242188e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6765376281738281e+02,
                      le:3.6456744384765625e+02 }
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
                  - { var:5, quality:3.6110150146484375e+02,
                      le:2.8840625000000000e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.5936880493164062e+02,
                      le:8.0115914344787598e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6021411132812500e+02,
                      le:4.2928979492187500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.8082748413085938e+01,
                      le:3.7787414550781250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.1756050109863281e+01,
                      le:2.5400775146484375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.5785503387451172e+01,
                      le:7.5200104713439941e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1697746276855469e+02,
                      le:3.7870953369140625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.0193800354003906e+02,
                      le:3.5398202514648438e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.7892356872558594e+01,
                      le:5.8577783203125000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.2800815582275391e+01,
                      le:8.2717955112457275e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.2279415130615234e+01,
                      le:4.5884655761718750e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0585233154296875e+03,
                      le:2.5928479003906250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:6.8066886901855469e+01,
                      le:3.9716261625289917e-01 }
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
                  - { var:1, quality:1.0313892822265625e+03,
                      le:1.4872111511230469e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0100314331054688e+02,
                      le:3.4861163330078125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.8641940307617188e+02,
                      le:5.7303448486328125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.5267414855957031e+02,
                      le:3.0634808349609375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.4981489562988281e+02,
                      le:4.4718695068359375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.1317657470703125e+01,
                      le:3.6559619140625000e+02 }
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
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.0342647552490234e+01,
                      le:7.4792431640625000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.5854286193847656e+01,
                      le:8.9936467162488043e-09 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.5578576660156250e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.7961883544921875e+02,
                      le:3.3445574951171875e+02 }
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
                  - { var:6, quality:2.5875812988281250e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.8396885986328125e+03,
                      le:9.8507940769195557e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.9081576538085938e+02,
                      le:1.3433123779296875e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6899068603515625e+03,
                      le:2.0618319702148438e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.0735981750488281e+02,
                      le:2.6462313842773438e+02 }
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
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4673017578125000e+03,
                      le:4.7492575073242188e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6198575439453125e+03,
                      le:6.5839990234375000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6292612304687500e+03,
                      le:4.1322961425781250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6399504394531250e+03,
                      le:4.4847845458984375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.6221396484375000e+03,
                      le:2.9958764648437500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6131845703125000e+03,
                      le:1.7359921264648438e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6126123046875000e+03,
                      le:4.2617288208007812e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6462950439453125e+03,
                      le:2.5831719970703125e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.1010086059570312e+01,
                      le:6.8411480712890625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.1268089294433594e+01,
                      le:7.6324850320816040e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.7203605651855469e+01,
                      le:1.0439375305175781e+02 }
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
                  - { var:1, quality:1.0825095367431641e+02,
                      le:7.6206066894531250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.2243148803710938e+01,
                      le:2.3531875610351562e+02 }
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
                  - { var:0, quality:6.4490592956542969e+01,
                      le:6.9482897949218750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.8157092285156250e+03,
                      le:5.2698436737060547e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.4594268798828125e+02,
                      le:5.7153625488281250e+02 }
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
               splits:
                  - { var:7, quality:1.0693795166015625e+03,
                      le:4.4371667480468750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.3248635864257812e+02,
                      le:8.4875482320785522e-01 }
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
                  - { var:9, quality:9.8975073242187500e+02,
                      le:3.2784326171875000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.8755999755859375e+02,
                      le:5.4163116455078125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.2526599121093750e+02,
                      le:9.8184001445770264e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.9002670288085938e+02,
                      le:9.9013704061508179e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.6664215087890625e+01,
                      le:5.0927896118164062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.3162559509277344e+01,
                      le:3.7291339111328125e+02 }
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
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.6506582031250000e+03,
                      le:8.1619155883789062e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.8166168212890625e+02,
                      le:7.3230242729187012e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.8889009094238281e+02,
                      le:5.2212613821029663e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.8046046447753906e+02,
                      le:5.2012036132812500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.3402229309082031e+01,
                      le:3.3414630126953125e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9014987945556641e+01,
                      le:1.4953715515136719e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.5030766601562500e+03,
                      le:3.9065780639648438e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2856384277343750e+03,
                      le:4.5615490722656250e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.1118463134765625e+02,
                      le:1.5084631347656250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.6462026977539062e+02,
                      le:3.0718896484375000e+02 }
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
                  - { var:6, quality:4.7686566162109375e+02,
                      le:1.8332347106933594e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8172766113281250e+02,
                      le:2.0865097045898438e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.5166693115234375e+02,
                      le:3.6357403564453125e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.5575512695312500e+02,
                      le:6.3426745605468750e+02 }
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
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.7750943603515625e+03,
                      le:1.4108535766601562e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.0484582519531250e+02,
                      le:1.7517009735107422e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.0243716430664062e+02,
                      le:5.2461413574218750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5006529235839844e+02,
                      le:2.1676806640625000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.6656097412109375e+01,
                      le:2.6352581787109375e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.1361639404296875e+02,
                      le:2.9359851074218750e+02 }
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
                  - { var:8, quality:1.4339913940429688e+02,
                      le:4.9355468750000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.3730243682861328e+01,
                      le:3.7610262632369995e-01 }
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
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.3046977539062500e+03,
                      le:1.6207095336914062e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0034015502929688e+03,
                      le:5.3150236606597900e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.5263793945312500e+02,
                      le:1.8488760375976562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3530456542968750e+02,
                      le:1.2104989624023438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.5838079833984375e+02,
                      le:2.1408297729492188e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.4673193359375000e+02,
                      le:7.4059707641601562e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.3371841430664062e+01,
                      le:2.1436874389648438e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.2429252624511719e+01,
                      le:4.9572729492187500e+02 }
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
                  - { var:6, quality:9.5653948974609375e+02,
                      le:3.5344262695312500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.2701133728027344e+01,
                      le:3.3497607421875000e+02 }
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
                  - { var:6, quality:3.8419274902343750e+02,
                      le:3.1359988403320312e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9617692565917969e+02,
                      le:1.5647087097167969e+02 }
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
               splits:
                  - { var:7, quality:3.3171817016601562e+02,
                      le:4.3040521240234375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6666378784179688e+02,
                      le:4.7526089477539062e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.8972583007812500e+02,
                      le:2.0527812194824219e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.7923564147949219e+02,
                      le:2.9090780019760132e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.4364639282226562e+01,
                      le:4.4135522460937500e+02 }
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
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.6293347167968750e+02,
                      le:4.6923004150390625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.9292837524414062e+02,
                      le:1.8847109985351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.8157681274414062e+02,
                      le:1.7218927001953125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.4163612365722656e+01,
                      le:5.6119842529296875e+02 }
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
                  - { var:6, quality:3.3712396240234375e+02,
                      le:5.2373046875000000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.8085435485839844e+02,
                      le:1.6280624389648438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1613850402832031e+02,
                      le:1.5490896606445312e+02 }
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
               splits:
                  - { var:0, quality:1.3957962036132812e+02,
                      le:3.9653778076171875e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.4364639282226562e+01,
                      le:3.7850469970703125e+02 }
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
                  - { var:7, quality:1.2055583953857422e+02,
                      le:4.7488211059570312e+02 }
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
                  - { var:8, quality:2.3977467346191406e+02,
                      le:3.9486151123046875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.8382951736450195e+01,
                      le:4.6947944164276123e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.8065858840942383e+01,
                      le:3.9365478515625000e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.3724420166015625e+02,
                      le:4.2425313591957092e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.7181306457519531e+02,
                      le:4.3661416625976562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3651425170898438e+02,
                      le:5.2799304199218750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.3276342391967773e+01,
                      le:5.0929635620117188e+02 }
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
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5555320739746094e+02,
                      le:3.5624481201171875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.4336593627929688e+01,
                      le:4.7187362670898438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0598125457763672e+01,
                      le:5.5230383300781250e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.5915734863281250e+03,
                      le:1.7037969970703125e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.2606964111328125e+02,
                      le:1.2460028076171875e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.4334675292968750e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.7389555664062500e+03,
                      le:3.7180184936523438e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.0002373046875000e+03,
                      le:1.9197949218750000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4722642822265625e+03,
                      le:3.1069586181640625e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.5353668212890625e+01,
                      le:1.0096813964843750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.1604077148437500e+02,
                      le:3.6427148437500000e+02 }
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
                  - { var:7, quality:2.4414375000000000e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7521895751953125e+03,
                      le:7.6595996093750000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7472645263671875e+03,
                      le:2.8922534179687500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6423924560546875e+03,
                      le:1.7359921264648438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6391135253906250e+03,
                      le:3.9340466308593750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.9465087890625000e+01,
                      le:2.1003073120117188e+02 }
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
                  - { var:6, quality:1.5701586914062500e+03,
                      le:4.2376879882812500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2818031311035156e+02,
                      le:3.3468353271484375e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.4646064758300781e+02,
                      le:4.1991040039062500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.9622142791748047e+01,
                      le:3.8280853271484375e+02 }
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
               splits:
                  - { var:6, quality:1.6852955627441406e+02,
                      le:4.0138253784179688e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.4366151428222656e+02,
                      le:7.8338021039962769e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:8.0544975280761719e+01,
                      le:8.6342084407806396e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.3150325775146484e+01,
                      le:4.0737158203125000e+02 }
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
               splits:
                  - { var:5, quality:8.7198193359375000e+02,
                      le:3.0585156250000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.2155871582031250e+02,
                      le:5.2553674316406250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7908569335937500e+01,
                      le:5.7372558593750000e+02 }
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
                  - { var:8, quality:8.4705029296875000e+02,
                      le:5.7397277832031250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.4564697265625000e+02,
                      le:6.3827685546875000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.2618383789062500e+02,
                      le:3.9701959228515625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.0478439331054688e+01,
                      le:1.2968905639648438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.3068267822265625e+01,
                      le:4.7459057617187500e+02 }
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
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.2435029602050781e+02,
                      le:3.9782046508789062e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2712550354003906e+02,
                      le:4.3673138427734375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.2200153350830078e+01,
                      le:4.5929064941406250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.4994714355468750e+02,
                      le:7.9292380809783936e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.5938867187500000e+02,
                      le:2.2727407836914062e+02 }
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
                  - { var:5, quality:1.2592971801757812e+02,
                      le:1.7621636962890625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6728933105468750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0194649658203125e+03,
                      le:1.0354585647583008e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.3742001953125000e+03,
                      le:4.2618405818939209e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2131690673828125e+03,
                      le:4.7345977783203125e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.9141491699218750e+02,
                      le:3.2079470825195312e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.6006953430175781e+02,
                      le:2.1265056729316711e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.1526333618164062e+02,
                      le:2.6227740478515625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.0714486694335938e+02,
                      le:4.8536083984375000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.1416882324218750e+02,
                      le:4.2143542480468750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.1445873260498047e+01,
                      le:2.0108763122558594e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.0220333099365234e+01,
                      le:3.2481038570404053e-01 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.7273628234863281e+01,
                      le:4.3769284057617188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0166394042968750e+02,
                      le:1.3344622802734375e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4605593872070312e+02,
                      le:4.1489575195312500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7683210754394531e+02,
                      le:2.2700781250000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0312377929687500e+02,
                      le:7.5953536987304688e+01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.1707717895507812e+02,
                      le:3.5443568229675293e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.9099246978759766e+01,
                      le:3.7881964445114136e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5349977111816406e+02,
                      le:3.4364685058593750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3283982849121094e+02,
                      le:2.3683491516113281e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.1403553009033203e+01,
                      le:3.4735775756835938e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.2277240753173828e+01,
                      le:2.8150274658203125e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7302311706542969e+02,
                      le:2.2446406555175781e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.1229072570800781e+01,
                      le:8.9243233203887939e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.0638005371093750e+03,
                      le:3.4780464172363281e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3565788574218750e+03,
                      le:1.8778883361816406e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.2452187500000000e+03,
                      le:5.3049877929687500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.2316333007812500e+03,
                      le:4.9389996337890625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.5671878662109375e+03,
                      le:2.2546745300292969e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6578471679687500e+03,
                      le:4.4095306396484375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5076186523437500e+03,
                      le:2.3286604309082031e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3950400390625000e+03,
                      le:4.0182077026367188e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.9795005798339844e+01,
                      le:4.0703717041015625e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.0564559936523438e+01,
                      le:2.6658270263671875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.1081172943115234e+01,
                      le:2.5350625610351562e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.9307800292968750e+02,
                      le:2.0785000610351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.7089822387695312e+02,
                      le:1.0418632030487061e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.4121917724609375e+02,
                      le:5.3897235107421875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.4335073852539062e+02,
                      le:6.9297233581542969e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.4798217773437500e+02,
                      le:4.0566809082031250e+02 }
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
               splits:
                  - { var:5, quality:2.5795816040039062e+02,
                      le:3.0000939941406250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.1714015197753906e+02,
                      le:2.0189726257324219e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.8349620819091797e+01,
                      le:4.5318527221679688e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.2669124603271484e+01,
                      le:5.8252638578414917e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.5578746795654297e+01,
                      le:4.9355468750000000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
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
                  - { var:8, quality:2.6105927734375000e+03,
                      le:1.7841668701171875e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.8083972167968750e+02,
                      le:2.0403125762939453e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.7677429199218750e+02,
                      le:1.7218927001953125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.8681026458740234e+01,
                      le:6.3680791854858398e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.7752548828125000e+03,
                      le:1.7927343750000000e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.0689733886718750e+03,
                      le:4.4411074829101562e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3956547851562500e+03,
                      le:1.6466882324218750e+02 }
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
                  - { var:9, quality:1.5042061767578125e+03,
                      le:4.1213433837890625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.7701885986328125e+02,
                      le:1.8659208679199219e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.8004205322265625e+02,
                      le:1.0275346040725708e+00 }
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
                  - { var:2, quality:8.2609674072265625e+02,
                      le:2.6540286254882812e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.1020623779296875e+02,
                      le:5.9492913818359375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.4132575988769531e+01,
                      le:1.2750995159149170e+00 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4329674072265625e+03,
                      le:4.2618405818939209e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0638284912109375e+03,
                      le:2.4132131958007812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.5793377685546875e+02,
                      le:2.3235726928710938e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.4002626037597656e+02,
                      le:2.8906314086914062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.3703697204589844e+01,
                      le:6.2415161132812500e+02 }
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
                  - { var:3, quality:2.3054214477539062e+02,
                      le:7.8940576314926147e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.2755747985839844e+02,
                      le:3.4735775756835938e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.3545208740234375e+02,
                      le:2.2611250305175781e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.3009017944335938e+02,
                      le:6.2819561767578125e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.9409429931640625e+02,
                      le:2.8914819335937500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0419461059570312e+02,
                      le:5.7256066894531250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.2258132934570312e+02,
                      le:2.5089187622070312e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.1075866699218750e+02,
                      le:5.0976889038085938e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4348297119140625e+02,
                      le:3.8558666992187500e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.9861032104492188e+02,
                      le:7.4673132324218750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2434382629394531e+02,
                      le:4.1186926269531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2536196899414062e+02,
                      le:3.6949768066406250e+02 }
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
               splits:
                  - { var:7, quality:7.4356475830078125e+01,
                      le:4.0259921264648438e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.6241203308105469e+01,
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
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.7640716552734375e+01,
                      le:4.7767901611328125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.7585403442382812e+01,
                      le:2.9694531250000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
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
                  - { var:5, quality:3.3584963378906250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.5066376953125000e+03,
                      le:4.4223243713378906e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.4275390625000000e+03,
                      le:4.0380700683593750e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0224110107421875e+03,
                      le:3.0145626831054688e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.8269714355468750e+02,
                      le:4.0967199707031250e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.7252044677734375e+02,
                      le:5.3747528076171875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.7529992675781250e+03,
                      le:1.3933181762695312e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.2595361328125000e+02,
                      le:5.6231695413589478e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.3153881835937500e+02,
                      le:4.7139913940429688e+02 }
            -
               depth: 5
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
                  - { var:6, quality:3.8391933441162109e+01,
                      le:3.1556024169921875e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.9365819931030273e+01,
                      le:1.6158717346191406e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.8889034271240234e+01,
                      le:6.6603589057922363e-01 }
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
                  - { var:7, quality:1.5458516845703125e+03,
                      le:1.6070486450195312e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4395330810546875e+03,
                      le:2.9389508056640625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.5613861083984375e+02,
                      le:1.7545033264160156e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.8727882385253906e+01,
                      le:7.3965752124786377e-01 }
            -
               depth: 7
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
                  - { var:4, quality:7.0110443115234375e+02,
                      le:8.3789312839508057e-01 }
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
                  - { var:6, quality:1.1476334228515625e+03,
                      le:4.1636712646484375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.6871954345703125e+02,
                      le:5.2720367431640625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.1356652832031250e+02,
                      le:1.0385206937789917e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.8233551025390625e+02,
                      le:1.6629374694824219e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.8141304016113281e+01,
                      le:1.7165469360351562e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.3024375915527344e+01,
                      le:4.0599578857421875e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.8868956298828125e+03,
                      le:2.8142517089843750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5033459472656250e+03,
                      le:2.5722094726562500e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5245524902343750e+03,
                      le:2.8403747558593750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.5463939666748047e+01,
                      le:3.0685156250000000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.0135446548461914e+01,
                      le:1.5481033325195312e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.5316055297851562e+02,
                      le:3.7806845092773438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4182757568359375e+02,
                      le:2.7206762695312500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.7875015258789062e+01,
                      le:3.9906109619140625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.2050842285156250e+01,
                      le:3.0250406265258789e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.1803520202636719e+01,
                      le:6.7747924804687500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.0808174133300781e+01,
                      le:3.6043658447265625e+02 }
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
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.9477487182617188e+02,
                      le:7.8963392972946167e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9951991271972656e+02,
                      le:5.4372607421875000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.6275039672851562e+02,
                      le:9.8608720302581787e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4233372497558594e+02,
                      le:8.9936467162488043e-09 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.8160729980468750e+02,
                      le:2.7700946044921875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.5337001037597656e+02,
                      le:4.3138342285156250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6263601684570312e+02,
                      le:4.8073193359375000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.5590148925781250e+01,
                      le:8.7469327449798584e-01 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.6698398437500000e+03,
                      le:1.7966052246093750e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.9717974853515625e+02,
                      le:1.4362799072265625e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0010888061523438e+03,
                      le:3.4281326293945312e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2693180084228516e+01,
                      le:1.1521406555175781e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.3249265136718750e+03,
                      le:5.7633972167968750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2453435058593750e+03,
                      le:3.1573410034179688e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9312994384765625e+03,
                      le:2.1557705688476562e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.9308565673828125e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.8698596191406250e+02,
                      le:6.7890869140625000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.6657745361328125e+02,
                      le:5.0765045166015625e+02 }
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
                  - { var:9, quality:6.5725775146484375e+02,
                      le:3.2819085693359375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.9207977294921875e+02,
                      le:4.2744836425781250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.0409326171875000e+02,
                      le:4.6437835693359375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.8691882324218750e+02,
                      le:3.3418618774414062e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.0302917480468750e+01,
                      le:9.2607033252716064e-01 }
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
                  - { var:6, quality:4.0860511779785156e+01,
                      le:6.4309307861328125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4736607666015625e+03,
                      le:2.5957208251953125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.3495570373535156e+02,
                      le:6.7345629882812500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0547705078125000e+02,
                      le:5.4607550048828125e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5714249267578125e+03,
                      le:2.0170333862304688e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4033906250000000e+03,
                      le:1.2076495361328125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2663703613281250e+03,
                      le:2.8403747558593750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2510496826171875e+03,
                      le:8.0457313537597656e+01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.5134182739257812e+02,
                      le:1.1381011962890625e+02 }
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
                  - { var:3, quality:3.4982994079589844e+01,
                      le:8.4153199195861816e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.9695422363281250e+02,
                      le:2.4626419067382812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.7503784179687500e+01,
                      le:4.6025067567825317e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.2681354522705078e+01,
                      le:3.4036593627929688e+02 }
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
                  - { var:8, quality:7.0353805541992188e+01,
                      le:4.3344232177734375e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.4316079711914062e+02,
                      le:4.5256927490234375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8745997619628906e+02,
                      le:2.3018408203125000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.9321794128417969e+02,
                      le:3.6783154296875000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3738455200195312e+02,
                      le:5.2784423828125000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5727696228027344e+02,
                      le:4.6889764404296875e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3276127624511719e+02,
                      le:3.1390203857421875e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0129537963867188e+03,
                      le:2.5927807617187500e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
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
                  - { var:8, quality:2.6466879882812500e+03,
                      le:1.7841668701171875e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.9941876220703125e+02,
                      le:1.0351613759994507e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0094454345703125e+03,
                      le:3.2829754638671875e+02 }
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
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3245354003906250e+03,
                      le:1.0777565002441406e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3450219726562500e+03,
                      le:4.3624005126953125e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.5787316894531250e+03,
                      le:1.6286563110351562e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0765305175781250e+03,
                      le:4.5864611816406250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.9058404541015625e+02,
                      le:5.3918450927734375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.7554553222656250e+02,
                      le:3.6807757568359375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.7001165771484375e+02,
                      le:3.2892324829101562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.4896720886230469e+01,
                      le:7.7225196361541748e-01 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5331746826171875e+03,
                      le:3.1269372558593750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5805841064453125e+03,
                      le:2.2319760131835938e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3157398681640625e+03,
                      le:1.7153439331054688e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1347568359375000e+03,
                      le:7.6388639211654663e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.1708572387695312e+01,
                      le:3.3157299804687500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.3402229309082031e+01,
                      le:3.8518692016601562e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.9192979431152344e+02,
                      le:3.5093106079101562e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0671963500976562e+02,
                      le:2.4785446166992188e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.6680804443359375e+02,
                      le:4.4450723266601562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.8228640747070312e+02,
                      le:2.4332656860351562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.9404806518554688e+02,
                      le:6.7345629882812500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.7139849853515625e+02,
                      le:2.1795678710937500e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4793769836425781e+02,
                      le:4.4269140625000000e+02 }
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
                  - { var:9, quality:2.7012283325195312e+02,
                      le:3.3316986083984375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1549241638183594e+02,
                      le:2.3269218444824219e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1228006744384766e+02,
                      le:4.2184790039062500e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4540737915039062e+02,
                      le:4.3686743164062500e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.1730065917968750e+02,
                      le:4.7130596160888672e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.2769000244140625e+02,
                      le:5.3709118652343750e+02 }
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
               splits:
                  - { var:3, quality:1.1344480895996094e+02,
                      le:8.4965258836746216e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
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
                  - { var:6, quality:2.6041113281250000e+03,
                      le:3.6882098388671875e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.3256347656250000e+03,
                      le:3.4923632812500000e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.4275992431640625e+03,
                      le:2.1913531494140625e+02 }
            -
               depth: 3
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
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.8272105712890625e+03,
                      le:7.3112106323242188e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.7673522949218750e+02,
                      le:4.3625704956054688e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.1562133789062500e+02,
                      le:1.2462647247314453e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.0918981933593750e+02,
                      le:2.8403747558593750e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.8102661132812500e+03,
                      le:4.2420196533203125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.9523031005859375e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8203273925781250e+03,
                      le:2.4202188110351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.7629877929687500e+03,
                      le:3.9361322021484375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.1442553710937500e+02,
                      le:3.2648162841796875e+02 }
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
                  - { var:2, quality:1.6935667724609375e+03,
                      le:3.9947137451171875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6775478515625000e+03,
                      le:1.0894351005554199e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.6684710693359375e+03,
                      le:2.2803012084960938e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.4698728942871094e+02,
                      le:2.3032019042968750e+02 }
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
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.8018775939941406e+01,
                      le:4.0155645751953125e+02 }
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
               splits:
                  - { var:8, quality:2.9698260498046875e+02,
                      le:5.3476843261718750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.4233592224121094e+02,
                      le:3.7042919921875000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.8390998840332031e+01,
                      le:4.0101214599609375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.2669124603271484e+01,
                      le:4.4421893310546875e+02 }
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
               splits:
                  - { var:5, quality:9.7397247314453125e+01,
                      le:2.1678125000000000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.8704924011230469e+02,
                      le:7.9713737964630127e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.7263285827636719e+02,
                      le:3.6732043457031250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.6159184265136719e+02,
                      le:4.8839752197265625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5373095703125000e+02,
                      le:4.5491622924804688e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6006506347656250e+02,
                      le:5.7244195556640625e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.8846203613281250e+02,
                      le:5.7818920898437500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.7069662475585938e+02,
                      le:7.0723602294921875e+02 }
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
               splits:
                  - { var:5, quality:2.0671411132812500e+02,
                      le:1.4454061889648438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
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
                  - { var:8, quality:2.5716403808593750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.1291015625000000e+02,
                      le:5.2036395263671875e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.7715850830078125e+01,
                      le:8.8571876525878906e+01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.3054758300781250e+03,
                      le:4.0564712524414062e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.9638085937500000e+02,
                      le:3.4402942657470703e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9819165039062500e+02,
                      le:1.3089785766601562e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7996728515625000e+03,
                      le:5.2249979972839355e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5256776123046875e+03,
                      le:3.7298332214355469e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1917947998046875e+03,
                      le:1.8778883361816406e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1387187500000000e+03,
                      le:-1.5429687500000000e+01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1296478271484375e+03,
                      le:6.3426745605468750e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.7111883544921875e+02,
                      le:2.4498324584960938e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.0965719604492188e+02,
                      le:1.3975781250000000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.8142382812500000e+02,
                      le:5.0678741455078125e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.7529754638671875e+02,
                      le:4.5491064453125000e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.7546398162841797e+01,
                      le:2.7197283935546875e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.4099774169921875e+02,
                      le:3.4322668457031250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.3263842773437500e+02,
                      le:1.9864355468750000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.8073474121093750e+02,
                      le:5.4188818359375000e+02 }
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
                  - { var:7, quality:3.2736505126953125e+02,
                      le:4.2646505737304688e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.4604742431640625e+02,
                      le:6.5064064025878906e+01 }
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
                  - { var:0, quality:1.8761744689941406e+02,
                      le:3.1572195434570312e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.6705333709716797e+01,
                      le:8.1712957763671875e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0467204589843750e+03,
                      le:3.4501629638671875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0300828857421875e+03,
                      le:3.7284112548828125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.2573706054687500e+02,
                      le:2.3815284729003906e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.3855503845214844e+02,
                      le:2.2243437194824219e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.7758098602294922e+01,
                      le:2.2612557983398438e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.9895336151123047e+01,
                      le:4.0173648071289062e+02 }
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
               splits:
                  - { var:6, quality:2.1301995849609375e+02,
                      le:4.4029223632812500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.0250238037109375e+02,
                      le:6.7035400867462158e-01 }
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
               splits:
                  - { var:8, quality:3.8550857543945312e+01,
                      le:3.2100213623046875e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.5633776855468750e+02,
                      le:1.3372970581054688e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3998329162597656e+02,
                      le:5.4205377197265625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1706867980957031e+02,
                      le:4.2330050659179688e+02 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.3403930664062500e+02,
                      le:1.6577188110351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.0052227783203125e+02,
                      le:5.6817181396484375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.2996209716796875e+02,
                      le:4.6494195556640625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.3881750488281250e+02,
                      le:1.0117526054382324e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.3074133300781250e+02,
                      le:9.3311214447021484e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.9646200180053711e+01,
                      le:9.6447038650512695e-01 }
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
               splits:
                  - { var:6, quality:3.7579547119140625e+02,
                      le:4.4127282714843750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.6148959350585938e+02,
                      le:4.6057705688476562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.9175247192382812e+01,
                      le:2.1831027221679688e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.4162548065185547e+01,
                      le:4.0870593261718750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.7928077697753906e+01,
                      le:2.9035595703125000e+02 }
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
               depth: 7
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6283845214843750e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:9.6742150878906250e+02,
                      le:3.9308981323242188e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.7407012939453125e+02,
                      le:1.1069135665893555e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.7453369140625000e+02,
                      le:2.0821876525878906e+01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.9071389160156250e+03,
                      le:1.6959219360351562e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9992244873046875e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.0580212402343750e+03,
                      le:2.1602270507812500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2405454101562500e+03,
                      le:4.3318133544921875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.5291290283203125e+02,
                      le:4.2298129272460938e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.8765985107421875e+02,
                      le:2.0867955017089844e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.3492454528808594e+01,
                      le:3.1036474609375000e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0862170410156250e+02,
                      le:1.3653906250000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6245224609375000e+03,
                      le:1.1047103881835938e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2220096435546875e+03,
                      le:1.7229885864257812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.0690007324218750e+03,
                      le:7.7134412527084351e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.9104309082031250e+01,
                      le:1.2563820648193359e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.8889034271240234e+01,
                      le:5.3265319824218750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.4693290710449219e+02,
                      le:2.1408297729492188e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8837127685546875e+02,
                      le:3.4142343139648438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:7.1317657470703125e+01,
                      le:6.2010598182678223e-01 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.1608013916015625e+02,
                      le:8.6228036880493164e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.2303546142578125e+02,
                      le:2.3718435668945312e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7282192993164062e+02,
                      le:5.6789697265625000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.0208535766601562e+02,
                      le:4.3342495727539062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.1359466552734375e+01,
                      le:4.0598034667968750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.2061967849731445e+01,
                      le:3.1947717285156250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.2306888580322266e+01,
                      le:9.4678354263305664e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.4562161254882812e+02,
                      le:3.5549719238281250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.3321591186523438e+02,
                      le:2.9046652221679688e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.3405380249023438e+02,
                      le:4.8400561523437500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.5627168273925781e+02,
                      le:8.7507897615432739e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.7672670364379883e+01,
                      le:5.3773571777343750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6665657043457031e+01,
                      le:4.3418975830078125e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.6640653991699219e+02,
                      le:3.7588989257812500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.5759454345703125e+02,
                      le:4.9836053466796875e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.0853771972656250e+03,
                      le:1.8445574951171875e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.6399416503906250e+03,
                      le:7.3787498474121094e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.8730124511718750e+03,
                      le:3.5057811737060547e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.4148052978515625e+03,
                      le:1.8778883361816406e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.2958883056640625e+03,
                      le:5.2673205566406250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.2822087402343750e+03,
                      le:6.3991345214843750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0387684326171875e+03,
                      le:7.0119400024414062e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.5320019531250000e+02,
                      le:3.1323550415039062e+02 }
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
                  - { var:7, quality:7.3154077148437500e+02,
                      le:1.6083659362792969e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.6428344726562500e+02,
                      le:3.7173352050781250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.9449758911132812e+02,
                      le:9.2242872714996338e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.2889376831054688e+02,
                      le:5.2281945800781250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.7049507141113281e+01,
                      le:5.8113305664062500e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.9871078491210938e+01,
                      le:3.2091751098632812e+02 }
            -
               depth: 8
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
                  - { var:6, quality:1.5225167236328125e+03,
                      le:3.6888882446289062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4227905273437500e+02,
                      le:1.4450561523437500e+02 }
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
                  - { var:4, quality:1.4466370849609375e+03,
                      le:1.0237736701965332e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4651500244140625e+03,
                      le:5.1349395751953125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.4596063232421875e+03,
                      le:8.5132568359375000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.4380874023437500e+03,
                      le:3.4057098388671875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.3343504333496094e+02,
                      le:3.5009112548828125e+02 }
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
                  - { var:0, quality:4.3068267822265625e+01,
                      le:8.9533251953125000e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.2417217254638672e+01,
                      le:5.7510668945312500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.5367630615234375e+03,
                      le:1.9687780761718750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2539267578125000e+03,
                      le:1.3240112364292145e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.9616949462890625e+02,
                      le:1.9917757809162140e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.2860263061523438e+02,
                      le:2.5990734863281250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.2188940429687500e+02,
                      le:2.4005865478515625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.1711843872070312e+02,
                      le:1.3986831665039062e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.5378942871093750e+02,
                      le:7.7134412527084351e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3638624572753906e+02,
                      le:5.2580926513671875e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.7411621093750000e+01,
                      le:4.2957550048828125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.3438018798828125e+01,
                      le:2.8180773925781250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5108947753906250e+01,
                      le:3.5226947021484375e+02 }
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
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.7552752685546875e+02,
                      le:2.9017449951171875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.0808174133300781e+01,
                      le:4.1119537353515625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.7347344970703125e+02,
                      le:2.3981176757812500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.3081262207031250e+02,
                      le:8.0115914344787598e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8897990417480469e+02,
                      le:3.8483593750000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.9980056762695312e+02,
                      le:1.4499380493164062e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.9622142791748047e+01,
                      le:4.7639361572265625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.1772180175781250e+02,
                      le:4.3138342285156250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.6836269378662109e+01,
                      le:3.2863943481445312e+02 }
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
                  - { var:8, quality:2.0488574218750000e+02,
                      le:3.9843597412109375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.9530192565917969e+02,
                      le:3.8615316772460938e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.9373724365234375e+02,
                      le:3.4275683593750000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.0229297637939453e+01,
                      le:4.5647473144531250e+02 }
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
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.5733503417968750e+03,
                      le:1.0993762969970703e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.4925712890625000e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.7877299804687500e+03,
                      le:1.6657031250000000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.8071302490234375e+03,
                      le:2.2916930913925171e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.0806829833984375e+02,
                      le:3.1558572387695312e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.1079492187500000e+02,
                      le:4.8586260986328125e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8167406082153320e+01,
                      le:1.9532681274414062e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.2543235778808594e+01,
                      le:3.3966302490234375e+02 }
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
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.6537541503906250e+03,
                      le:8.0469558715820312e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.0150775146484375e+02,
                      le:3.1694824218750000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.8571728515625000e+02,
                      le:4.0880485534667969e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.2162345886230469e+01,
                      le:4.6475430297851562e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.4439575195312500e+02,
                      le:4.1900001525878906e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9069064331054688e+02,
                      le:3.2060778808593750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.8915562438964844e+02,
                      le:6.2110610961914062e+01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.5479302978515625e+02,
                      le:2.9334750366210938e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.8746273803710938e+02,
                      le:1.8795681762695312e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.3709893798828125e+02,
                      le:1.9717303466796875e+02 }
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
               splits:
                  - { var:4, quality:5.1815844726562500e+02,
                      le:7.6232409477233887e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.4476312255859375e+02,
                      le:4.2519958496093750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.6168246459960938e+02,
                      le:4.4668222045898438e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5455311584472656e+02,
                      le:3.6167510986328125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6044076538085938e+02,
                      le:3.6765679931640625e+02 }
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
                  - { var:8, quality:7.0813644409179688e+01,
                      le:3.2056674194335938e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5258792724609375e+03,
                      le:2.3991348266601562e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2831264648437500e+03,
                      le:1.5663082885742188e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.1172530517578125e+03,
                      le:6.9536244869232178e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.6878634643554688e+02,
                      le:1.2623062133789062e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.3379623413085938e+01,
                      le:6.6764251708984375e+01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.9079032897949219e+02,
                      le:4.2489724731445312e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.9790672302246094e+01,
                      le:2.4443780517578125e+02 }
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
               splits:
                  - { var:0, quality:1.4641540527343750e+02,
                      le:1.7107595825195312e+02 }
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
                  - { var:9, quality:3.4536724853515625e+02,
                      le:2.4002085876464844e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.1269891357421875e+02,
                      le:4.1144818115234375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.0651570129394531e+02,
                      le:3.5095977783203125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2070485687255859e+02,
                      le:2.5041229248046875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0609529113769531e+02,
                      le:3.8658496093750000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.5634044647216797e+01,
                      le:3.6688357543945312e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.5108947753906250e+01,
                      le:1.7828457641601562e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3477680969238281e+02,
                      le:5.4366625976562500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.7698860168457031e+01,
                      le:3.8728637695312500e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.9517864227294922e+01,
                      le:7.3760925292968750e+02 }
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
                  - { var:6, quality:3.9152591705322266e+01,
                      le:4.5929064941406250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0927824401855469e+02,
                      le:4.0160040283203125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.8029975891113281e+01,
                      le:5.6182348632812500e+02 }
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
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0426439208984375e+03,
                      le:1.8515625000000000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.9515063476562500e+02,
                      le:4.7882363891601562e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.4541595458984375e+02,
                      le:5.2045202636718750e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6783715820312500e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:9.9716369628906250e+02,
                      le:3.9308981323242188e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4555981445312500e+03,
                      le:1.0764959716796875e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.1284848632812500e+03,
                      le:4.0564712524414062e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.9158685302734375e+02,
                      le:5.3177493810653687e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.4490592956542969e+01,
                      le:3.2865682983398438e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2758537597656250e+03,
                      le:3.9786676025390625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8212442626953125e+03,
                      le:2.0417358398437500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.9773760986328125e+02,
                      le:3.1136154174804688e+02 }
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
                  - { var:8, quality:1.4826663818359375e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0470273437500000e+03,
                      le:4.8365576171875000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.2004241943359375e+02,
                      le:1.6286563110351562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.9683349609375000e+02,
                      le:3.3468975830078125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.6241203308105469e+01,
                      le:4.1798120117187500e+02 }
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
               splits:
                  - { var:5, quality:1.7781152343750000e+02,
                      le:2.4193280029296875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4505525207519531e+02,
                      le:4.2713977050781250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4842776489257812e+02,
                      le:3.9371221923828125e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0662640380859375e+02,
                      le:4.1216436767578125e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.2949897766113281e+01,
                      le:4.4269140625000000e+02 }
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
               splits:
                  - { var:4, quality:5.7459247589111328e+01,
                      le:4.1194140911102295e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.1767630004882812e+02,
                      le:4.5610412597656250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5108947753906250e+01,
                      le:5.3606323242187500e+02 }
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
                  - { var:6, quality:4.4110424804687500e+02,
                      le:4.3873724365234375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.7086389160156250e+02,
                      le:4.6890411376953125e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.6479010009765625e+02,
                      le:5.0377532958984375e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.9558264160156250e+02,
                      le:7.0723602294921875e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.5822590332031250e+03,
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
                  - { var:5, quality:2.8947600097656250e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.7737722167968750e+03,
                      le:3.6868130493164062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3688226318359375e+03,
                      le:2.7720025634765625e+02 }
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
                  - { var:7, quality:2.4473098144531250e+03,
                      le:4.4932565307617188e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7030123291015625e+03,
                      le:5.0973303222656250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6664082031250000e+03,
                      le:4.2407055664062500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6378925781250000e+03,
                      le:4.1107485961914062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.8930164337158203e+01,
                      le:4.6443225097656250e+02 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.4728198242187500e+02,
                      le:5.4175531005859375e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.6716827392578125e+02,
                      le:4.8138418579101562e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5321870117187500e+03,
                      le:4.2618405818939209e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0708385009765625e+03,
                      le:5.9151515960693359e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.0834338378906250e+02,
                      le:2.7767175292968750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.0925209045410156e+01,
                      le:4.3201861572265625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4668872833251953e+01,
                      le:5.3591687011718750e+02 }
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
                  - { var:6, quality:4.0620938110351562e+02,
                      le:3.4826812744140625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.9209893798828125e+02,
                      le:2.7821563720703125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.1149945068359375e+02,
                      le:3.4200067138671875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.0252688598632812e+02,
                      le:5.0524957275390625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.2969753265380859e+01,
                      le:4.9919485473632812e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.7237896728515625e+02,
                      le:1.3986831665039062e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.1295831298828125e+02,
                      le:2.3933544921875000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.9047570800781250e+02,
                      le:1.2076495361328125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.7608493041992188e+02,
                      le:2.7891406250000000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.2795074462890625e+01,
                      le:1.7425531005859375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.8932147979736328e+01,
                      le:1.3538226318359375e+02 }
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
                  - { var:9, quality:2.7581094360351562e+02,
                      le:3.6657870483398438e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7054776000976562e+02,
                      le:3.3642178344726562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.4374057769775391e+01,
                      le:5.0572326660156250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.6449211120605469e+01,
                      le:2.7960797119140625e+02 }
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
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.4986976623535156e+02,
                      le:7.4742724609375000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4428735351562500e+02,
                      le:5.7171276855468750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.3860626220703125e+01,
                      le:2.8894238281250000e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.4335487365722656e+01,
                      le:3.2226397705078125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.6460861206054688e+01,
                      le:3.6042425537109375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.2795074462890625e+01,
                      le:1.0712928466796875e+03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5081435546875000e+03,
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
                  - { var:8, quality:2.6900063476562500e+03,
                      le:5.7633972167968750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.6465300292968750e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.0795927734375000e+03,
                      le:1.9058261108398438e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.4974559326171875e+03,
                      le:1.0021875381469727e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.6190448760986328e+01,
                      le:6.2110610961914062e+01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.4114971923828125e+02,
                      le:3.6427148437500000e+02 }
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
                  - { var:8, quality:1.9740655517578125e+03,
                      le:4.8881121826171875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5842442626953125e+03,
                      le:2.4193280029296875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.5170170898437500e+03,
                      le:4.1119824218750000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4902252197265625e+03,
                      le:6.7345629882812500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4577664794921875e+03,
                      le:1.6965327453613281e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0360500488281250e+03,
                      le:1.1664002990722656e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9659851074218750e+02,
                      le:1.7794696044921875e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.5008261108398438e+02,
                      le:1.0385206937789917e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.4089315795898438e+02,
                      le:2.1252030944824219e+02 }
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
                  - { var:5, quality:1.8361755371093750e+02,
                      le:1.4566561889648438e+02 }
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
               splits:
                  - { var:4, quality:1.5528153991699219e+02,
                      le:3.9526915550231934e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0775241088867188e+02,
                      le:2.1866850280761719e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.8144729614257812e+01,
                      le:4.6253775024414062e+02 }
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
               splits:
                  - { var:6, quality:6.3138923645019531e+01,
                      le:4.0492181396484375e+02 }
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
                  - { var:1, quality:1.1283951568603516e+02,
                      le:7.3035583496093750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.8236465454101562e+01,
                      le:3.7957495117187500e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.1157940673828125e+02,
                      le:4.5351647949218750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.6664569091796875e+02,
                      le:9.7968750000000000e+01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.7183776855468750e+02,
                      le:1.2835106849670410e+00 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.6976043701171875e+02,
                      le:3.1691406250000000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.6767858886718750e+02,
                      le:4.5508831787109375e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0987374267578125e+03,
                      le:2.5316874694824219e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6322612304687500e+03,
                      le:1.7592034912109375e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.3359442138671875e+02,
                      le:3.4281326293945312e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4380830078125000e+03,
                      le:1.0764968872070312e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.3741093750000000e+03,
                      le:3.1573410034179688e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1161661376953125e+03,
                      le:1.6800109863281250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.2465849609375000e+03,
                      le:1.6657031250000000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.4497224121093750e+03,
                      le:5.7634130859375000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0968543701171875e+03,
                      le:4.5279620361328125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.1351043701171875e+02,
                      le:1.0347597599029541e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.0278808593750000e+02,
                      le:3.7022518920898438e+02 }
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
                  - { var:5, quality:1.6205205078125000e+03,
                      le:2.7621249389648438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5599195556640625e+03,
                      le:1.1092919921875000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4502435302734375e+03,
                      le:2.4769442749023438e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4359127197265625e+03,
                      le:1.7258125305175781e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.6722404479980469e+01,
                      le:3.4155120849609375e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.2041090393066406e+02,
                      le:3.9152685546875000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1599192810058594e+02,
                      le:4.0408901977539062e+02 }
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
                  - { var:7, quality:1.7295828247070312e+02,
                      le:4.3265258789062500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.6949790954589844e+01,
                      le:3.4996691894531250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.0037185668945312e+01,
                      le:6.0610760498046875e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0447076416015625e+02,
                      le:5.8888476562500000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.0400267028808594e+02,
                      le:7.9842078685760498e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.5552764892578125e+01,
                      le:8.0044360351562500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.6919006347656250e+01,
                      le:4.0115191650390625e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5693845214843750e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3426518554687500e+03,
                      le:2.0913629150390625e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3342464599609375e+03,
                      le:3.0853143310546875e+02 }
            -
               depth: 3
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
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.2111965332031250e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6171864013671875e+03,
                      le:2.1912967440584907e-06 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.6725033569335938e+02,
                      le:5.1715063476562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.9370239257812500e+01,
                      le:2.3883613586425781e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.0045792236328125e+03,
                      le:4.6923004150390625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6342235107421875e+03,
                      le:9.9841594696044922e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6385620117187500e+03,
                      le:2.1209161376953125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0495369873046875e+03,
                      le:5.4536682128906250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.4163612365722656e+01,
                      le:2.3399775695800781e+02 }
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
                  - { var:8, quality:7.0000238037109375e+02,
                      le:4.1109268188476562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6774449157714844e+02,
                      le:2.9715869140625000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.0781895446777344e+02,
                      le:6.8150708007812500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1574482727050781e+02,
                      le:5.5605975341796875e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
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
                  - { var:1, quality:1.1401808166503906e+02,
                      le:3.1419573974609375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.3173179626464844e+01,
                      le:5.4197521972656250e+02 }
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
                  - { var:5, quality:6.7015228271484375e+02,
                      le:2.4824531555175781e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.9484786987304688e+01,
                      le:5.2277600097656250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.7056365966796875e+01,
                      le:3.8243652343750000e+02 }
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
                  - { var:2, quality:5.6031732177734375e+02,
                      le:1.1357243347167969e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.8325561523437500e+02,
                      le:3.3157299804687500e+02 }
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
                  - { var:6, quality:1.8186244201660156e+02,
                      le:4.4127282714843750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.6980064392089844e+01,
                      le:2.8342285156250000e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.8992507934570312e+01,
                      le:4.4366668701171875e+02 }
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
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0017135009765625e+03,
                      le:5.2025154113769531e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.7804266357421875e+02,
                      le:4.8138134765625000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.5980291748046875e+02,
                      le:6.2844543457031250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.1595825958251953e+02,
                      le:7.3790562152862549e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.9623735351562500e+03,
                      le:1.8015156555175781e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.1094091796875000e+03,
                      le:5.1211524963378906e+01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2025090332031250e+03,
                      le:2.1443286132812500e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2617656250000000e+03,
                      le:3.8687249755859375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.9517541503906250e+02,
                      le:5.0632708740234375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8097288818359375e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.6394958496093750e+02,
                      le:1.6451748657226562e+02 }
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
                  - { var:8, quality:2.0760974121093750e+03,
                      le:5.2376727294921875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6421514892578125e+03,
                      le:4.2298129272460938e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.5503946533203125e+03,
                      le:8.6340765380859375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5439995117187500e+03,
                      le:3.5496783447265625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.3166937255859375e+02,
                      le:3.3078353881835938e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9752313613891602e+01,
                      le:1.0634843444824219e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5489964294433594e+02,
                      le:4.5345605468750000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.4030677795410156e+01,
                      le:3.5297915649414062e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.9621447753906250e+02,
                      le:5.7633972167968750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4875086669921875e+03,
                      le:1.5235670471191406e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.1431367187500000e+03,
                      le:1.9386599731445312e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0817237548828125e+03,
                      le:2.8514373779296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1863777160644531e+02,
                      le:2.5990734863281250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.6514045715332031e+01,
                      le:5.2165356445312500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.5716102600097656e+01,
                      le:4.2875827026367188e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.5179049682617188e+02,
                      le:5.2921154785156250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.0533990478515625e+02,
                      le:3.8358544921875000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4102220153808594e+02,
                      le:5.0572326660156250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0430809020996094e+02,
                      le:6.6672802734375000e+02 }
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
                  - { var:9, quality:3.7359301757812500e+02,
                      le:3.9341476440429688e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.2235595703125000e+02,
                      le:3.3293902587890625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.5672100830078125e+02,
                      le:7.3286560058593750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.7415140151977539e+01,
                      le:1.6775463521480560e-01 }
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
               splits:
                  - { var:8, quality:1.1431922912597656e+02,
                      le:4.7767901611328125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.8582756042480469e+01,
                      le:6.6254681348800659e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.2142501831054688e+01,
                      le:3.3669400024414062e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.8681026458740234e+01,
                      le:1.8557342529296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.1225585937500000e+01,
                      le:3.6042425537109375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9014987945556641e+01,
                      le:4.7326116943359375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6959182128906250e+03,
                      le:1.7877679443359375e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.0377774658203125e+03,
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
                  - { var:4, quality:2.3475095214843750e+03,
                      le:4.2618405818939209e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3779494628906250e+03,
                      le:1.8231748962402344e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.8020541381835938e+02,
                      le:5.5787023925781250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2274574279785156e+02,
                      le:3.0335330200195312e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3649586486816406e+02,
                      le:5.6904760742187500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.9692172241210938e+02,
                      le:4.6752362060546875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1778250732421875e+03,
                      le:2.7621249389648438e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0294735107421875e+03,
                      le:5.6232812500000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.0305045166015625e+03,
                      le:9.9788355827331543e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.9581579589843750e+02,
                      le:3.4382580566406250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.7374795532226562e+02,
                      le:2.3726489257812500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.5950050354003906e+01,
                      le:8.8219159841537476e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.9927597045898438e+02,
                      le:4.8424334716796875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.0960670471191406e+01,
                      le:2.9028768920898438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.9941371917724609e+01,
                      le:4.4428753662109375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.2061967849731445e+01,
                      le:9.0023958683013916e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.0729235839843750e+03,
                      le:5.7634130859375000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.9003453369140625e+03,
                      le:2.4531619262695312e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.3151977539062500e+02,
                      le:1.1864843750000000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.4072883605957031e+01,
                      le:4.0362237548828125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.4875640869140625e+01,
                      le:2.9746664428710938e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9733304977416992e+01,
                      le:2.3000903320312500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.9148508071899414e+01,
                      le:1.4131250000000000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6705333709716797e+01,
                      le:5.1406744384765625e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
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
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6681527099609375e+03,
                      le:3.4331607055664062e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5466575927734375e+03,
                      le:2.2229949951171875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4889245605468750e+03,
                      le:3.7468252563476562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.8550857543945312e+01,
                      le:2.6587500000000000e+02 }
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
               splits:
                  - { var:9, quality:1.5000672607421875e+03,
                      le:3.3357678222656250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.4267894287109375e+03,
                      le:4.4593769311904907e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.8029975891113281e+01,
                      le:3.6958972167968750e+02 }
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
               splits:
                  - { var:7, quality:1.4064420166015625e+03,
                      le:3.9183862304687500e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.4811111450195312e+02,
                      le:5.3144763183593750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.6518611907958984e+01,
                      le:3.3445935058593750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.8208331298828125e+02,
                      le:4.4660681152343750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.0176586914062500e+02,
                      le:6.4393753051757812e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:8.6573646545410156e+01,
                      le:5.7080053710937500e+02 }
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
                  - { var:4, quality:2.7355993652343750e+02,
                      le:1.1100199222564697e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.8323269653320312e+02,
                      le:4.6761553955078125e+02 }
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
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.2279467773437500e+02,
                      le:2.7757537841796875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.7359008789062500e+01,
                      le:4.8625262451171875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.3855155944824219e+01,
                      le:5.0283241271972656e-01 }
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
                  - { var:7, quality:4.8637130737304688e+01,
                      le:5.0474890136718750e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.5269768066406250e+03,
                      le:1.6957272338867188e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.4917541503906250e+02,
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.6400170898437500e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1305578613281250e+03,
                      le:2.1197229003906250e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.4478686523437500e+02,
                      le:1.4426542663574219e+02 }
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
                  - { var:7, quality:2.5830764160156250e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7252268066406250e+03,
                      le:2.4214591979980469e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6909396972656250e+03,
                      le:8.4341503906250000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7744998779296875e+03,
                      le:5.0970880126953125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7287095947265625e+03,
                      le:1.0287477970123291e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7232207031250000e+03,
                      le:9.4148230552673340e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.0151458740234375e+01,
                      le:9.4894206523895264e-01 }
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
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0776686859130859e+02,
                      le:4.1045336914062500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.8896152343750000e+03,
                      le:5.7563488769531250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0365830078125000e+03,
                      le:4.4599218750000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1163593750000000e+03,
                      le:5.2549047851562500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.1291330718994141e+02,
                      le:3.9705972290039062e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9.5346733093261719e+01,
                      le:3.6897781372070312e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.3173179626464844e+01,
                      le:2.9848974609375000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.2795074462890625e+01,
                      le:3.2443905639648438e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.6449211120605469e+01,
                      le:5.2102899169921875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0858028564453125e+03,
                      le:1.3653906250000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0600887451171875e+03,
                      le:7.6537713623046875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0586320800781250e+03,
                      le:2.9834347534179688e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.3835528564453125e+02,
                      le:3.2940509033203125e+02 }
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
                  - { var:1, quality:1.4872927856445312e+02,
                      le:3.6698333740234375e+02 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.0507341308593750e+03,
                      le:8.5762232542037964e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.2165042877197266e+02,
                      le:6.1651379394531250e+02 }
            -
               depth: 6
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
                  - { var:0, quality:2.5512348632812500e+03,
                      le:8.1592460632324219e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.8460485839843750e+02,
                      le:8.5929071903228760e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3537487792968750e+02,
                      le:7.8750686645507812e+01 }
            -
               depth: 3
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
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4047905273437500e+03,
                      le:1.7966052246093750e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.8567675781250000e+02,
                      le:2.0821876525878906e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.8845996093750000e+02,
                      le:1.1072107553482056e+00 }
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
                  - { var:1, quality:1.8014177246093750e+03,
                      le:2.7007774353027344e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0930268554687500e+03,
                      le:2.0215980529785156e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2741453857421875e+03,
                      le:4.6244102478027344e+01 }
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
               splits:
                  - { var:7, quality:1.3597384033203125e+03,
                      le:2.1677255249023438e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4048763427734375e+03,
                      le:4.1233471679687500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1905218505859375e+03,
                      le:3.7326089477539062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:9.0337225341796875e+02,
                      le:7.3346557617187500e+02 }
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
                  - { var:9, quality:9.7490551757812500e+02,
                      le:4.2230819702148438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0096193847656250e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.6875689697265625e+02,
                      le:3.9470074462890625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.3994451904296875e+02,
                      le:2.6094061279296875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.2759429931640625e+02,
                      le:1.8659208679199219e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.7617260742187500e+02,
                      le:4.8812237548828125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1836916351318359e+02,
                      le:1.4332061767578125e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.6323257446289062e+01,
                      le:3.1859686279296875e+02 }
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
               splits:
                  - { var:4, quality:1.1115383911132812e+02,
                      le:7.1689885854721069e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.2007891845703125e+02,
                      le:5.3951837158203125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7054893493652344e+02,
                      le:4.0991067504882812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.0148630523681641e+02,
                      le:2.0375441014766693e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.8741986083984375e+02,
                      le:3.7607202148437500e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.8788796997070312e+02,
                      le:5.0476232910156250e+02 }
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
                  - { var:4, quality:6.8775863647460938e+01,
                      le:3.0207842588424683e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.9856052398681641e+01,
                      le:2.2567747497558594e+02 }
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
               splits:
                  - { var:8, quality:6.1196250915527344e+01,
                      le:5.8207763671875000e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6258637695312500e+03,
                      le:1.7347735595703125e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.6738708496093750e+02,
                      le:5.3002355957031250e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.3198440551757812e+01,
                      le:4.1136383056640625e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3106889648437500e+03,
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
                  - { var:9, quality:2.3830649414062500e+03,
                      le:4.3649060058593750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.1156577148437500e+03,
                      le:8.1619140625000000e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.6999243164062500e+02,
                      le:3.1347573852539062e+02 }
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
                  - { var:6, quality:2.2030478515625000e+03,
                      le:4.1167364501953125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5899182128906250e+03,
                      le:5.2062492370605469e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1463288574218750e+03,
                      le:3.7326089477539062e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0468438720703125e+03,
                      le:4.7767901611328125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.5993579101562500e+02,
                      le:4.2322122192382812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.3437512207031250e+02,
                      le:3.9470074462890625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.1677587890625000e+02,
                      le:3.4867650811065687e-06 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.2455999755859375e+02,
                      le:1.0275346040725708e+00 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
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
                  - { var:5, quality:1.3606617736816406e+02,
                      le:2.0802812194824219e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:8.8662887573242188e+01,
                      le:2.6028424072265625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.8448959350585938e+01,
                      le:2.3082284545898438e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0903087615966797e+02,
                      le:4.2667382812500000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0128344726562500e+02,
                      le:8.0059924316406250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.8470724487304688e+02,
                      le:1.3098674011230469e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.9316824340820312e+02,
                      le:3.2510375976562500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.8094174194335938e+02,
                      le:4.3873724365234375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.5331567382812500e+02,
                      le:3.5376263427734375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.8030487060546875e+02,
                      le:6.0361944580078125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.6722404479980469e+01,
                      le:4.7960064697265625e+02 }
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
                  - { var:7, quality:1.0882550048828125e+02,
                      le:5.8204138183593750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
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
                  - { var:2, quality:2.5277109375000000e+03,
                      le:4.0551452636718750e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.6483831787109375e+02,
                      le:1.2445137023925781e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.5290649414062500e+03,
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
                  - { var:8, quality:2.3911796875000000e+03,
                      le:5.7243890380859375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2383459472656250e+03,
                      le:7.4223541259765625e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.5407126464843750e+03,
                      le:2.8421472167968750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.3359448242187500e+03,
                      le:4.2444067382812500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3570581054687500e+03,
                      le:4.9388992309570312e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5395402832031250e+03,
                      le:4.2064251708984375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4163115234375000e+03,
                      le:4.6083047485351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.5010189208984375e+03,
                      le:2.0763043212890625e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.4299914550781250e+03,
                      le:3.2283615112304688e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4767303466796875e+03,
                      le:6.6687622070312500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4338370361328125e+03,
                      le:2.8250509643554688e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9766287231445312e+02,
                      le:4.1906683349609375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.0257110595703125e+02,
                      le:1.2913648986816406e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.6855508422851562e+02,
                      le:2.6703125000000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.3815573120117188e+02,
                      le:4.7123547363281250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.1143562316894531e+01,
                      le:1.4980780029296875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.3883434295654297e+01,
                      le:5.8599462890625000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.1331201171875000e+02,
                      le:3.9285827636718750e+02 }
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
                  - { var:7, quality:1.6806745910644531e+02,
                      le:4.6418948364257812e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.3860626220703125e+01,
                      le:3.3436874389648438e+02 }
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
                  - { var:6, quality:1.4053562927246094e+02,
                      le:5.7536816406250000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.4353157043457031e+01,
                      le:3.9789785766601562e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:7.6907608032226562e+01,
                      le:1.5557656860351562e+02 }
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
                  - { var:4, quality:4.0229297637939453e+01,
                      le:4.0105140209197998e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.9591857910156250e+01,
                      le:3.8394537353515625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.9809985351562500e+02,
                      le:1.5223852539062500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3530456542968750e+02,
                      le:4.5377850341796875e+02 }
            -
               depth: 5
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.6459916992187500e+03,
                      le:8.1619155883789062e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0119868164062500e+03,
                      le:3.1347573852539062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4434326171875000e+03,
                      le:1.7792846679687500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.9738226318359375e+02,
                      le:2.0403125762939453e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.9120880126953125e+02,
                      le:1.7218927001953125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.3703697204589844e+01,
                      le:6.3680791854858398e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.9883509521484375e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1760974121093750e+03,
                      le:1.2157599639892578e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1092202148437500e+03,
                      le:4.1186926269531250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5587204589843750e+03,
                      le:3.3366842651367188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.7344018554687500e+02,
                      le:3.6622991943359375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.7498526000976562e+02,
                      le:2.5076245117187500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.2795074462890625e+01,
                      le:9.1878437995910645e-01 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1679805908203125e+03,
                      le:2.0040483093261719e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.8351593017578125e+02,
                      le:3.3934329223632812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.3964820861816406e+01,
                      le:2.3964718627929688e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.7262084960937500e+01,
                      le:7.4867370605468750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.8619071960449219e+01,
                      le:3.9310430908203125e+02 }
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
                  - { var:8, quality:5.7321130371093750e+02,
                      le:4.8311828613281250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6218431091308594e+02,
                      le:2.4102499389648438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.5313629150390625e+01,
                      le:6.4499578857421875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.8990814208984375e+01,
                      le:3.4826208496093750e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1802929687500000e+02,
                      le:4.5558151245117188e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.3402229309082031e+01,
                      le:3.3840142822265625e+02 }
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
               splits:
                  - { var:8, quality:1.0316394805908203e+02,
                      le:3.7081481933593750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.9764285278320312e+02,
                      le:4.3873724365234375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.3543334960937500e+02,
                      le:5.8035546875000000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.8596044921875000e+02,
                      le:2.5247343444824219e+02 }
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
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.2628046875000000e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.2014467773437500e+03,
                      le:8.4041671752929688e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3452481689453125e+03,
                      le:1.6355021667480469e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3419598388671875e+03,
                      le:3.8047207641601562e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.2584631347656250e+02,
                      le:4.4972424316406250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.1415328979492188e+01,
                      le:4.2437091064453125e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5660559082031250e+03,
                      le:4.5901080322265625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6766405029296875e+03,
                      le:1.4343014526367188e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.4990500488281250e+03,
                      le:4.1900001525878906e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9211070251464844e+02,
                      le:3.1727288818359375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.0394332885742188e+01,
                      le:5.2773657226562500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8156574707031250e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.5915981445312500e+03,
                      le:4.3281884765625000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6388315429687500e+03,
                      le:5.0973303222656250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6074544677734375e+03,
                      le:4.1384088134765625e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.5896219482421875e+03,
                      le:9.1895139217376709e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.6241203308105469e+01,
                      le:3.3804705810546875e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.2284408569335938e+01,
                      le:4.6088122558593750e+02 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.4447415161132812e+02,
                      le:6.1495019531250000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6789810791015625e+03,
                      le:2.6464657592773438e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.6897918701171875e+01,
                      le:7.7468490600585938e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.7215980224609375e+03,
                      le:1.9143905639648438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3845284423828125e+03,
                      le:2.7898126220703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3404191894531250e+03,
                      le:3.2900628662109375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.0275817871093750e+02,
                      le:7.3016643524169922e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.2550148010253906e+01,
                      le:3.6764843750000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.7182319641113281e+01,
                      le:4.4557034301757812e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.1244653320312500e+02,
                      le:3.3927670288085938e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.2308642578125000e+02,
                      le:7.9874801635742188e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2628987121582031e+02,
                      le:3.0010314941406250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.3784172058105469e+01,
                      le:3.1598425292968750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.3450065612792969e+01,
                      le:4.8644909667968750e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.5608772277832031e+01,
                      le:3.9858581542968750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.0343845367431641e+01,
                      le:3.5148516845703125e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.0738718032836914e+01,
                      le:2.6076251220703125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.4099108886718750e+02,
                      le:4.9124252319335938e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7700059509277344e+02,
                      le:2.3307110595703125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.6580535888671875e+01,
                      le:7.0354479980468750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.7439826965332031e+01,
                      le:2.3793594360351562e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.7884941101074219e+01,
                      le:2.8665469360351562e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.3883434295654297e+01,
                      le:3.8203134155273438e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.1565292968750000e+03,
                      le:1.6286563110351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4445488281250000e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.1278063964843750e+02,
                      le:1.2559968566894531e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.1556445312500000e+02,
                      le:1.1072107553482056e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.0815769042968750e+03,
                      le:5.7497967529296875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5547258300781250e+03,
                      le:7.4249359130859375e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1321611328125000e+03,
                      le:1.6964143371582031e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3659868164062500e+03,
                      le:3.8138409423828125e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0444384765625000e+02,
                      le:4.5931445312500000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4397918701171875e+02,
                      le:3.1069586181640625e+02 }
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
                  - { var:7, quality:5.7727862548828125e+02,
                      le:4.2980004882812500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.6109350585937500e+03,
                      le:3.7580358982086182e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1628742675781250e+03,
                      le:2.5530058288574219e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1529558105468750e+03,
                      le:2.3642655944824219e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.8864074707031250e+02,
                      le:3.7936352539062500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.6575162887573242e+01,
                      le:2.5702309608459473e-01 }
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
                  - { var:0, quality:3.7150430297851562e+02,
                      le:2.7946777343750000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.1167207336425781e+02,
                      le:2.3789062500000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.0872413635253906e+02,
                      le:2.9682989501953125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.0849234008789062e+02,
                      le:6.2819561767578125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.6385330200195312e+02,
                      le:7.3389661312103271e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5859950256347656e+02,
                      le:2.6298120117187500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.5450172424316406e+01,
                      le:3.2073539495468140e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.8889034271240234e+01,
                      le:3.7252902984619141e-09 }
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
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.9124145507812500e+02,
                      le:1.1355170440673828e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.9819094848632812e+02,
                      le:3.4761206054687500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.5389230346679688e+02,
                      le:2.4591442871093750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.7255939483642578e+01,
                      le:4.2107843017578125e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1189147949218750e+02,
                      le:3.3739971923828125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.6376669311523438e+02,
                      le:2.3872636413574219e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.3210794067382812e+02,
                      le:8.1211749267578125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1205215454101562e+02,
                      le:3.6254428100585938e+02 }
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
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.6320794677734375e+02,
                      le:3.8996044921875000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3067901611328125e+02,
                      le:2.6140200805664062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.6306872558593750e+02,
                      le:7.3035583496093750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3578820800781250e+02,
                      le:2.7734918212890625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.2993870544433594e+02,
                      le:8.5460960865020752e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.3390827178955078e+01,
                      le:5.5648358154296875e+02 }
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
                  - { var:8, quality:4.0229297637939453e+01,
                      le:5.1254455566406250e+02 }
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
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.0993327636718750e+03,
                      le:1.6698593139648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.4536071777343750e+03,
                      le:7.4759902954101562e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9532414550781250e+03,
                      le:5.7243890380859375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8463875732421875e+03,
                      le:3.0976135253906250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.1506145019531250e+03,
                      le:1.5789157104492188e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3107167968750000e+03,
                      le:4.9388992309570312e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1731888427734375e+03,
                      le:4.8419982910156250e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1624293212890625e+03,
                      le:1.3826159667968750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.1345598144531250e+03,
                      le:4.7294003295898438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1663834228515625e+03,
                      le:4.2543170166015625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.1486697998046875e+03,
                      le:2.0476458740234375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0134183959960938e+03,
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
                  - { var:6, quality:3.9154449462890625e+02,
                      le:2.5707357788085938e+02 }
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
               splits:
                  - { var:9, quality:1.6940457153320312e+02,
                      le:2.7427539062500000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.7069019317626953e+01,
                      le:3.0164297485351562e+02 }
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
                  - { var:5, quality:1.4304710388183594e+02,
                      le:1.5643594360351562e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.3170166015625000e+01,
                      le:3.6022283935546875e+02 }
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
                  - { var:9, quality:3.7498043060302734e+01,
                      le:3.0519647216796875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.1723789215087891e+01,
                      le:1.3960156250000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.5996950683593750e+03,
                      le:1.5788861083984375e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2636221923828125e+03,
                      le:1.9516873168945312e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1710009765625000e+03,
                      le:6.3449394226074219e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4081590270996094e+02,
                      le:2.7350177001953125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2982293701171875e+02,
                      le:3.5600054931640625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.0478439331054688e+01,
                      le:4.2582983398437500e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6870356750488281e+02,
                      le:2.5632443237304688e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2345927429199219e+02,
                      le:9.1696965694427490e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1633856964111328e+02,
                      le:2.0013751220703125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.1283279418945312e+02,
                      le:2.9402524232864380e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.0729789733886719e+02,
                      le:4.0182289481163025e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.7436087036132812e+02,
                      le:7.9953294992446899e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5745465087890625e+02,
                      le:4.2678665161132812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:9.8926666259765625e+01,
                      le:4.0662878417968750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.7939888000488281e+01,
                      le:1.2274228668212891e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.9516029357910156e+01,
                      le:3.6174960327148438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.4326923370361328e+01,
                      le:2.9495013427734375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.8221111297607422e+01,
                      le:3.9245324707031250e+02 }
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
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3754988098144531e+02,
                      le:5.3185754394531250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.3700787353515625e+02,
                      le:3.8394537353515625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3987994384765625e+02,
                      le:2.4025634765625000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4946670532226562e+02,
                      le:4.3897583007812500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6.0636989593505859e+01,
                      le:2.7946777343750000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.8062248229980469e+01,
                      le:2.8306768798828125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.7766662597656250e+01,
                      le:4.1784899902343750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.0767288208007812e+01,
                      le:2.9944866895675659e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.0151458740234375e+01,
                      le:3.9391033935546875e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.0702552032470703e+02,
                      le:5.7890905761718750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.9721664428710938e+01,
                      le:4.7779653930664062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.8625671386718750e+01,
                      le:4.3117733764648438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.6575162887573242e+01,
                      le:5.0854135131835938e+02 }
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
                  - { var:4, quality:5.4263450622558594e+01,
                      le:3.3801269531250000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.4634719848632812e+01,
                      le:5.0034719848632812e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.2968860626220703e+01,
                      le:3.5572286987304688e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.6384406738281250e+03,
                      le:1.0777697753906250e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6713427734375000e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5258662109375000e+03,
                      le:3.1573510742187500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0034279174804688e+03,
                      le:2.7720025634765625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.0875656738281250e+03,
                      le:3.5331774902343750e+02 }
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
                  - { var:5, quality:2.4114475097656250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.5946884765625000e+03,
                      le:5.7745202636718750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.8738360595703125e+03,
                      le:1.0347597599029541e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.8668859863281250e+03,
                      le:7.6595996093750000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9423793945312500e+03,
                      le:5.2376727294921875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.8938894042968750e+03,
                      le:9.2345666885375977e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.8446265869140625e+03,
                      le:4.6098748779296875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5992260742187500e+02,
                      le:1.8259062194824219e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.0605304718017578e+01,
                      le:4.3115316772460938e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.4820327758789062e+01,
                      le:1.8659208679199219e+02 }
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
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.1825685501098633e+01,
                      le:8.0145501708984375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.2772468566894531e+01,
                      le:5.7510668945312500e+02 }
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
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.9874407958984375e+02,
                      le:4.5196594238281250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3634265136718750e+02,
                      le:3.9636029052734375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3205342102050781e+02,
                      le:3.0013827514648438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.1082946777343750e+02,
                      le:6.7747924804687500e+02 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.6781341552734375e+01,
                      le:1.4319398498535156e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.6449211120605469e+01,
                      le:1.1427885437011719e+02 }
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
                  - { var:0, quality:5.3285057067871094e+01,
                      le:7.4608471679687500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.4047473907470703e+01,
                      le:5.7636120605468750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.1329338073730469e+01,
                      le:4.9042364501953125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.8155927658081055e+01,
                      le:4.4371667480468750e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.8239013671875000e+02,
                      le:3.1628125000000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.7269818115234375e+02,
                      le:5.2256072998046875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.6709591674804688e+02,
                      le:7.9842078685760498e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3274070739746094e+02,
                      le:3.9825469970703125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.0217895507812500e+01,
                      le:3.9789785766601562e+02 }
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
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.4935317382812500e+03,
                      le:3.1543276977539062e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.0159967041015625e+03,
                      le:2.1681134033203125e+02 }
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
                  - { var:9, quality:2.3175080566406250e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.1476894531250000e+03,
                      le:1.5731936645507812e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.8129315185546875e+02,
                      le:6.2243408203125000e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.6203961181640625e+02,
                      le:5.1033996582031250e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.5211425781250000e+01,
                      le:4.3985150146484375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.6705333709716797e+01,
                      le:3.0732488632202148e-01 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.3425680541992188e+02,
                      le:6.6072753906250000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1666336822509766e+02,
                      le:6.7195762634277344e+01 }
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
                  - { var:4, quality:1.4207298278808594e+02,
                      le:2.3269023001194000e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.4896720886230469e+01,
                      le:9.8474812507629395e-01 }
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
               splits:
                  - { var:6, quality:1.2808692932128906e+02,
                      le:4.9008245849609375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.3693481445312500e+01,
                      le:2.1541352844238281e+02 }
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
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5918552246093750e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.2114941406250000e+02,
                      le:3.5331774902343750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.1615650939941406e+02,
                      le:2.2654574584960938e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7892951660156250e+03,
                      le:2.2770625305175781e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5973577880859375e+03,
                      le:6.1357250976562500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.5954576416015625e+03,
                      le:4.1917727661132812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5959802246093750e+03,
                      le:3.9454992675781250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6326354980468750e+02,
                      le:3.0932427978515625e+02 }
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
                  - { var:7, quality:1.5411453857421875e+03,
                      le:4.2281970214843750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.5512390136718750e+03,
                      le:1.0287477970123291e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.3276342391967773e+01,
                      le:8.6198562383651733e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.7687580108642578e+01,
                      le:6.7171643066406250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.2686195373535156e+01,
                      le:4.3160049438476562e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.0980197143554688e+02,
                      le:1.6571966552734375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5193431091308594e+02,
                      le:1.7855947875976562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.6018554687500000e+02,
                      le:3.5791561889648438e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.5476477050781250e+02,
                      le:4.5850384521484375e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3901181030273438e+02,
                      le:5.4342639160156250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7789533996582031e+02,
                      le:3.9124313354492188e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.6678775787353516e+01,
                      le:3.0809033203125000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.3931545257568359e+01,
                      le:2.3959121704101562e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8776699829101562e+02,
                      le:3.9705972290039062e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.6512019348144531e+02,
                      le:6.2249898910522461e-01 }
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
                  - { var:3, quality:3.3402229309082031e+01,
                      le:7.7747523784637451e-01 }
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
                  - { var:8, quality:1.1532704162597656e+02,
                      le:3.8966821289062500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.4500653076171875e+02,
                      le:5.1392663574218750e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.6554333496093750e+02,
                      le:4.3498254394531250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.1580725097656250e+02,
                      le:-1.5896874427795410e+01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.5387668457031250e+03,
                      le:8.1619140625000000e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.3064447021484375e+02,
                      le:5.3177493810653687e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.4371496582031250e+03,
                      le:1.2413080596923828e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.3904707031250000e+03,
                      le:3.4764060974121094e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.1123356933593750e+03,
                      le:3.4874224853515625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.9520648193359375e+02,
                      le:4.8191326904296875e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.7804498291015625e+02,
                      le:2.7038162231445312e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.0394288330078125e+03,
                      le:1.6191058349609375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1165787353515625e+03,
                      le:3.4613027954101562e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0250469970703125e+03,
                      le:8.9038742065429688e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.6054039001464844e+01,
                      le:3.8657894897460938e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.0478439331054688e+01,
                      le:1.6186288452148438e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.9588389587402344e+02,
                      le:1.1128814697265625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.9567530822753906e+02,
                      le:4.1784228515625000e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6287971191406250e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.8265994262695312e+02,
                      le:1.9909747314453125e+02 }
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
                  - { var:7, quality:1.7459161376953125e+03,
                      le:4.2050039672851562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5574844970703125e+03,
                      le:4.6158966064453125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.5700814208984375e+03,
                      le:3.9129791259765625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5331804199218750e+03,
                      le:4.2258782958984375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.2555944824218750e+02,
                      le:2.4407812500000000e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.3148004150390625e+03,
                      le:1.0385206937789917e+00 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.2306888580322266e+01,
                      le:1.5596646118164062e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.2162345886230469e+01,
                      le:5.2684246826171875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.2508129882812500e+02,
                      le:9.3439294433593750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.0652423095703125e+02,
                      le:5.3560644531250000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1701657104492188e+02,
                      le:1.4319398498535156e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0822010040283203e+02,
                      le:7.8031182861328125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.4083337402343750e+02,
                      le:4.4170642089843750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.0758613586425781e+01,
                      le:6.0250787353515625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.7506808471679688e+02,
                      le:1.3433125305175781e+02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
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
                  - { var:6, quality:2.5043515625000000e+03,
                      le:3.7254312133789062e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3366457519531250e+03,
                      le:2.1816320800781250e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.4443001708984375e+03,
                      le:3.0853149414062500e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.7788922119140625e+02,
                      le:2.5183010864257812e+02 }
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
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3870529785156250e+03,
                      le:4.2050039672851562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6741147460937500e+03,
                      le:2.2243437194824219e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6293576660156250e+03,
                      le:7.1496118164062500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6196776123046875e+03,
                      le:2.6443951416015625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.5135190429687500e+03,
                      le:3.8998773193359375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.8983940124511719e+01,
                      le:3.4294076538085938e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3202951049804688e+02,
                      le:3.3792999267578125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.2715217590332031e+01,
                      le:4.9443457031250000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.9472122192382812e+01,
                      le:2.5345625305175781e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1745081329345703e+02,
                      le:4.4428753662109375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2220389556884766e+02,
                      le:6.2195110321044922e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1351255798339844e+02,
                      le:2.4004556274414062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.7182319641113281e+01,
                      le:2.4710185241699219e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2489078369140625e+03,
                      le:7.5140762329101562e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.0947386474609375e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.9755523681640625e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2393688964843750e+02,
                      le:1.3954125976562500e+02 }
            -
               depth: 6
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
                  - { var:0, quality:3.1539361572265625e+02,
                      le:3.5471392822265625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.4649362564086914e+01,
                      le:3.1075274658203125e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.4554553222656250e+02,
                      le:2.2727407836914062e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.9683618164062500e+02,
                      le:1.4100283813476562e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.4062902832031250e+02,
                      le:1.4200691223144531e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.9227801513671875e+02,
                      le:1.1750312805175781e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.6321868896484375e+01,
                      le:5.3020483398437500e+02 }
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
               splits:
                  - { var:9, quality:6.8138494873046875e+02,
                      le:3.5206060791015625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.5539154052734375e+01,
                      le:2.9364282226562500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.3390827178955078e+01,
                      le:5.3396325683593750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.5692462158203125e+02,
                      le:4.5858416748046875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4995455932617188e+02,
                      le:2.4351181030273438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4160618591308594e+02,
                      le:3.8920831298828125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.8886913299560547e+01,
                      le:3.1463906168937683e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.0710502624511719e+01,
                      le:4.8335876464843750e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6347072753906250e+03,
                      le:1.7347735595703125e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3726064453125000e+03,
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
                  - { var:8, quality:2.4284006347656250e+03,
                      le:5.7505603027343750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.5256040039062500e+03,
                      le:1.6287344360351562e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6369227294921875e+03,
                      le:7.0093719482421875e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2422373046875000e+03,
                      le:2.8421472167968750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.9166774749755859e+01,
                      le:2.2133726501464844e+02 }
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
               splits:
                  - { var:1, quality:1.3160660400390625e+03,
                      le:4.1227215576171875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3084125976562500e+03,
                      le:4.0189559936523438e+02 }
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
                  - { var:6, quality:6.7867309570312500e+01,
                      le:3.5688079833984375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.6975469970703125e+02,
                      le:4.5945776367187500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.4492156982421875e+02,
                      le:3.3314376831054688e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.3408020019531250e+01,
                      le:2.2116589355468750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4269725799560547e+01,
                      le:3.7977938842773438e+02 }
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
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5577836914062500e+03,
                      le:2.2879287719726562e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3176437988281250e+03,
                      le:2.4536856079101562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2787862548828125e+03,
                      le:1.2766477966308594e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.0974087524414062e+02,
                      le:2.8068591308593750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1507568359375000e+02,
                      le:1.9611874389648438e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.0274642944335938e+01,
                      le:1.1810762023925781e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.8459994506835938e+02,
                      le:3.9895129394531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.2105545043945312e+02,
                      le:2.2421966552734375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.7126855468750000e+02,
                      le:3.9483493041992188e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.5516787719726562e+02,
                      le:6.7345629882812500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.4245135498046875e+02,
                      le:2.6587500000000000e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.0572119140625000e+02,
                      le:5.8879461669921875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8090254211425781e+02,
                      le:4.6433764648437500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:7.9885749816894531e+01,
                      le:8.4787178039550781e-01 }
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
                  - { var:0, quality:1.3295845031738281e+02,
                      le:8.0059924316406250e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.8942156982421875e+02,
                      le:1.8690777587890625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.2848120117187500e+02,
                      le:6.0796923828125000e+02 }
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
               splits:
                  - { var:8, quality:1.1910265350341797e+02,
                      le:5.8301080322265625e+02 }
            -
               depth: 5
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.7147194824218750e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0297482910156250e+03,
                      le:1.1072107553482056e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.0332600097656250e+03,
                      le:1.4298016357421875e+02 }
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
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.3537963867187500e+03,
                      le:2.1677255249023438e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.6921340332031250e+03,
                      le:1.6657031250000000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1542907714843750e+03,
                      le:5.7505297851562500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.5799770507812500e+03,
                      le:3.8135446166992188e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1161791992187500e+03,
                      le:8.0208915710449219e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1134058837890625e+03,
                      le:3.6293182373046875e+02 }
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
                  - { var:1, quality:7.8681320190429688e+01,
                      le:1.5322503662109375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.7786506652832031e+01,
                      le:3.7977938842773438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.8666961669921875e+02,
                      le:4.9770556640625000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.1720172119140625e+02,
                      le:7.3112106323242188e+01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.9516029357910156e+01,
                      le:5.9267139434814453e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.0622186279296875e+02,
                      le:3.1568014526367188e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.0358886718750000e+02,
                      le:3.9978466796875000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5949940490722656e+02,
                      le:1.5328125000000000e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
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
               splits:
                  - { var:2, quality:1.7400966796875000e+03,
                      le:1.5614825439453125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5104979248046875e+03,
                      le:1.5768348693847656e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2012338867187500e+03,
                      le:1.2958929443359375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.4238685607910156e+01,
                      le:1.3346371459960938e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.1242126464843750e+02,
                      le:2.1408297729492188e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1157337951660156e+02,
                      le:1.7377499389648438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1825685501098633e+01,
                      le:5.9191369628906250e+02 }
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
                  - { var:0, quality:9.3395240783691406e+01,
                      le:2.8442056274414062e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.3769610595703125e+02,
                      le:5.0566653442382812e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4066827392578125e+02,
                      le:2.6934155273437500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3423170471191406e+02,
                      le:4.2794622802734375e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5108947753906250e+01,
                      le:2.6607415771484375e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.1410757446289062e+02,
                      le:7.4481665039062500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.6645138549804688e+02,
                      le:5.4450238037109375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.2064144897460938e+02,
                      le:2.4830468750000000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0672821044921875e+02,
                      le:3.8877258300781250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.3701591491699219e+01,
                      le:2.3014843750000000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.3276279449462891e+01,
                      le:3.5923394775390625e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.9097862243652344e+01,
                      le:3.2477484130859375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.5158500671386719e+01,
                      le:3.7327514648437500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.0199336242675781e+02,
                      le:4.0351528930664062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.7182319641113281e+01,
                      le:5.2548254394531250e+02 }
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
               splits:
                  - { var:7, quality:1.7711218261718750e+02,
                      le:5.1498913574218750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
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
                  - { var:6, quality:1.1805900573730469e+02,
                      le:3.5741131591796875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.1708165740966797e+02,
                      le:8.9058288574218750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.2286991119384766e+01,
                      le:5.0840243530273438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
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
                  - { var:5, quality:3.1591879882812500e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.6133171386718750e+03,
                      le:7.3799285888671875e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.8948746337890625e+03,
                      le:3.7196166992187500e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1884974365234375e+03,
                      le:5.3692645263671875e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.2280554199218750e+02,
                      le:5.4409015178680420e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.8417449951171875e+02,
                      le:6.1016070842742920e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.9643499755859375e+02,
                      le:1.5843374633789062e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.6551445007324219e+01,
                      le:1.9455651855468750e+02 }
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
               splits:
                  - { var:9, quality:1.5656446838378906e+02,
                      le:1.7049938964843750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5846271514892578e+01,
                      le:3.0399951171875000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5815673828125000e+02,
                      le:1.8369003295898438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.0658233642578125e+01,
                      le:2.1529669189453125e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.1983966064453125e+02,
                      le:5.6884551048278809e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:8.5840972900390625e+02,
                      le:1.0893978881835938e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.5961212158203125e+02,
                      le:2.6348456740379333e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.1560148239135742e+01,
                      le:2.3572920262813568e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.5613677978515625e+02,
                      le:2.9503387451171875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6881845092773438e+02,
                      le:3.1729449462890625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.3045104980468750e+01,
                      le:2.4787786865234375e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.9365819931030273e+01,
                      le:1.9245843505859375e+02 }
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
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7126887512207031e+02,
                      le:5.1834814453125000e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.8058319091796875e+02,
                      le:1.3516853332519531e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.5701745605468750e+02,
                      le:2.7473202514648438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.0842718505859375e+02,
                      le:3.3585943603515625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3815017700195312e+02,
                      le:9.8145812988281250e+01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.9843490600585938e+01,
                      le:5.0984375000000000e+01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.5456642150878906e+01,
                      le:4.7794440388679504e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.4668872833251953e+01,
                      le:2.8584133911132812e+02 }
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
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0658697509765625e+02,
                      le:3.8252539062500000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.7751258850097656e+01,
                      le:8.0098915100097656e-01 }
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
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3374428710937500e+03,
                      le:1.3820733642578125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4094840087890625e+03,
                      le:1.3661500549316406e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1581782226562500e+03,
                      le:6.0706365966796875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.1453533935546875e+03,
                      le:1.8090664672851562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.7419787597656250e+02,
                      le:1.8081068420410156e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.0724951171875000e+02,
                      le:4.8091625976562500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.7868743896484375e+02,
                      le:2.0056817626953125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6002011108398438e+02,
                      le:2.5390965270996094e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5850218200683594e+02,
                      le:1.7026164245605469e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.2527278900146484e+01,
                      le:1.4980937194824219e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1857122802734375e+02,
                      le:3.1822418212890625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8543582153320312e+02,
                      le:3.4198449707031250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.4405025482177734e+01,
                      le:7.6997256278991699e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.0229297637939453e+01,
                      le:3.8813702392578125e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5938685302734375e+03,
                      le:2.2482853698730469e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3295312500000000e+03,
                      le:7.4878895282745361e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.1992926025390625e+03,
                      le:1.0852163696289062e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4039865112304688e+02,
                      le:2.5020127868652344e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4039184570312500e+02,
                      le:7.7962183952331543e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.2795074462890625e+01,
                      le:2.5806250000000000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4568229675292969e+02,
                      le:3.1912188720703125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.1960391235351562e+02,
                      le:7.4792431640625000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.3639015197753906e+02,
                      le:2.2260781860351562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.6149192810058594e+01,
                      le:3.7513336181640625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.4109278869628906e+02,
                      le:3.6336395263671875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9676966857910156e+02,
                      le:5.1498913574218750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8323844909667969e+02,
                      le:2.3513281250000000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.5759216308593750e+01,
                      le:3.1413961791992188e+02 }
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
               splits:
                  - { var:5, quality:1.6530041503906250e+02,
                      le:2.4193280029296875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.8787137985229492e+01,
                      le:2.7237265014648438e+02 }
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
               splits:
                  - { var:1, quality:1.7219845581054688e+02,
                      le:1.2766230773925781e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9622142791748047e+01,
                      le:3.1760311889648438e+02 }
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
               splits:
                  - { var:8, quality:1.5797363281250000e+02,
                      le:4.5113085937500000e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.7663520812988281e+01,
                      le:4.2346752929687500e+02 }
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
                  - { var:3, quality:1.3972135925292969e+02,
                      le:7.7495688199996948e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3391629028320312e+02,
                      le:6.7783105468750000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.4009387969970703e+01,
                      le:6.4549035644531250e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.0093215332031250e+03,
                      le:1.6735311889648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5935190429687500e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.3582519531250000e+03,
                      le:3.1069586181640625e+02 }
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
                  - { var:9, quality:2.3319072265625000e+03,
                      le:4.1213433837890625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6165872802734375e+03,
                      le:5.0970880126953125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.5530721435546875e+03,
                      le:3.4744628906250000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.8413995361328125e+02,
                      le:3.6830462646484375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.9292400360107422e+01,
                      le:3.5905688476562500e+02 }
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
                  - { var:1, quality:5.6195397949218750e+02,
                      le:3.2945233154296875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.7255939483642578e+01,
                      le:3.8967529296875000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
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
                  - { var:6, quality:9.7542150878906250e+02,
                      le:5.8799304199218750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.2759811401367188e+01,
                      le:1.4566561889648438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.5231527099609375e+03,
                      le:1.1355170440673828e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2279324951171875e+03,
                      le:1.8273765563964844e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.0653953552246094e+01,
                      le:5.9443554687500000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.1860894775390625e+03,
                      le:1.2623062133789062e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.7600338745117188e+02,
                      le:6.6072753906250000e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.6169955444335938e+02,
                      le:9.0584707260131836e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.6449211120605469e+01,
                      le:3.1678125000000000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.1633700561523438e+02,
                      le:3.7081481933593750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.9292276000976562e+02,
                      le:3.4515014648437500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3008004760742188e+02,
                      le:2.5843750000000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.2103660583496094e+01,
                      le:1.8065780639648438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.4971786499023438e+01,
                      le:4.0187463378906250e+02 }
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
                  - { var:7, quality:8.0458595275878906e+01,
                      le:4.4982083129882812e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.4760964965820312e+02,
                      le:5.3476843261718750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.4966033935546875e+02,
                      le:5.4366625976562500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.9975155639648438e+02,
                      le:8.7545537948608398e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.9840034484863281e+01,
                      le:2.8387234497070312e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.5477050781250000e+01,
                      le:4.5517871093750000e+02 }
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
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.1792136230468750e+03,
                      le:1.7904687500000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4566423339843750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.7880822753906250e+02,
                      le:1.0827752351760864e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.0604147949218750e+03,
                      le:4.4411074829101562e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4589128417968750e+03,
                      le:3.1069586181640625e+02 }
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
                  - { var:9, quality:1.3703365478515625e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.9964489746093750e+02,
                      le:3.8304025268554688e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.1181469726562500e+02,
                      le:1.0249867439270020e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.6600317382812500e+02,
                      le:2.6241430664062500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.4612347412109375e+02,
                      le:1.2725536823272705e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.4902996826171875e+02,
                      le:4.5010180664062500e+02 }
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
                  - { var:7, quality:2.1654417037963867e+01,
                      le:4.5597885131835938e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7109609375000000e+03,
                      le:2.2535836791992188e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4082714843750000e+03,
                      le:2.4932754516601562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3897966308593750e+03,
                      le:9.3675851821899414e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2823222656250000e+03,
                      le:2.8514373779296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.3522257995605469e+02,
                      le:6.6370201110839844e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2593420410156250e+02,
                      le:3.2402966308593750e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.3619061279296875e+02,
                      le:7.9953294992446899e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6649844360351562e+02,
                      le:3.7081481933593750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0621794891357422e+02,
                      le:2.8963626098632812e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.1268089294433594e+01,
                      le:5.4941174316406250e+02 }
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
                  - { var:0, quality:8.8649986267089844e+01,
                      le:5.6978204345703125e+02 }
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
               splits:
                  - { var:8, quality:2.1371208190917969e+02,
                      le:5.6166247558593750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2011566162109375e+02,
                      le:6.1334350585937500e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.1406372070312500e+02,
                      le:2.7240106201171875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.0530661010742188e+02,
                      le:3.7631112670898438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.8606660461425781e+02,
                      le:3.7804284667968750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2878932189941406e+02,
                      le:4.2146496582031250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3098056030273438e+02,
                      le:2.4127030944824219e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.4226081848144531e+01,
                      le:3.9334785938262939e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.8652751922607422e+01,
                      le:6.7626696777343750e+02 }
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
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0290547943115234e+02,
                      le:3.3293902587890625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.6966430664062500e+01,
                      le:3.5134997558593750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.9508422851562500e+01,
                      le:3.0177655029296875e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.5920634765625000e+03,
                      le:1.0993896484375000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.5190920410156250e+03,
                      le:4.3582833862304688e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7363496093750000e+03,
                      le:3.6884851074218750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.2699719238281250e+03,
                      le:2.0901921081542969e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.8599664306640625e+02,
                      le:1.0144691467285156e+02 }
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
                  - { var:5, quality:2.4171525878906250e+03,
                      le:1.8525000000000000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6586579589843750e+03,
                      le:1.0249867439270020e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7616047363281250e+03,
                      le:5.0970880126953125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6872534179687500e+03,
                      le:1.8379217529296875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6804920654296875e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5828115234375000e+03,
                      le:1.4315625000000000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.5325592041015625e+01,
                      le:1.4599531555175781e+02 }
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
               splits:
                  - { var:9, quality:1.1072756958007812e+02,
                      le:3.6808026123046875e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0810154724121094e+02,
                      le:3.9111734008789062e+02 }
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
                  - { var:9, quality:8.4238685607910156e+01,
                      le:3.8243652343750000e+02 }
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
                  - { var:8, quality:1.0150747680664062e+03,
                      le:5.2665173339843750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.5761206054687500e+02,
                      le:3.0587344360351562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.8591976928710938e+02,
                      le:2.7767175292968750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.0593885803222656e+02,
                      le:6.8150708007812500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.0808174133300781e+01,
                      le:4.0259921264648438e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4983525085449219e+02,
                      le:1.3434927368164062e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4456423950195312e+02,
                      le:4.5725012207031250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.2469505310058594e+01,
                      le:6.6378068923950195e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2776392364501953e+02,
                      le:3.7081481933593750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.6449211120605469e+01,
                      le:3.5692504882812500e+02 }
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
               splits:
                  - { var:3, quality:1.2943937683105469e+02,
                      le:8.7469327449798584e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.2345013427734375e+02,
                      le:9.4701480865478516e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.4009387969970703e+01,
                      le:5.4712103271484375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:9.0307568359375000e+02,
                      le:5.8035546875000000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.2600097656250000e+02,
                      le:5.5304870605468750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.5892463684082031e+02,
                      le:8.7391746044158936e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.2656047363281250e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.5367324218750000e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.8872119140625000e+02,
                      le:3.5496783447265625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.0320954589843750e+03,
                      le:4.2087487792968750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0490539550781250e+03,
                      le:1.6683081054687500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6241295166015625e+03,
                      le:3.4368096923828125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.2310600585937500e+03,
                      le:1.6196789550781250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.3980996704101562e+02,
                      le:1.3174844360351562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.1815505981445312e+01,
                      le:2.9191149902343750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.0762832641601562e+01,
                      le:4.6705340576171875e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.8053042602539062e+02,
                      le:6.4393753051757812e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.8135494232177734e+01,
                      le:4.5864611816406250e+02 }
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
                  - { var:1, quality:4.6589413452148438e+02,
                      le:4.7792926025390625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.5642858886718750e+02,
                      le:3.7022518920898438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.8508514404296875e+02,
                      le:5.1199401855468750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.6693057250976562e+02,
                      le:3.6006015014648438e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0852135009765625e+03,
                      le:5.9853930664062500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.1036026000976562e+01,
                      le:1.3433125305175781e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7678470458984375e+03,
                      le:2.8343643188476562e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.5703541259765625e+03,
                      le:2.5621850585937500e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5196917724609375e+03,
                      le:5.6351135253906250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.4215562744140625e+03,
                      le:7.6388639211654663e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4720521545410156e+02,
                      le:1.2305392456054688e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.0625717163085938e+01,
                      le:5.1883264160156250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.4249885559082031e+01,
                      le:3.6921957397460938e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4999169921875000e+02,
                      le:4.2943389892578125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.7670837402343750e+02,
                      le:5.0168371582031250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.9158535766601562e+02,
                      le:3.8116583251953125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3346211242675781e+02,
                      le:4.0621740722656250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.8018775939941406e+01,
                      le:2.4600183105468750e+02 }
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
                  - { var:9, quality:7.5838027954101562e+01,
                      le:3.1843850708007812e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.4588264465332031e+01,
                      le:3.0809033203125000e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4800981140136719e+02,
                      le:2.8848809814453125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.7658972167968750e+02,
                      le:1.6124899291992188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.0217895507812500e+01,
                      le:1.5188217163085938e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0552336883544922e+02,
                      le:4.8069494628906250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.9722511291503906e+01,
                      le:2.3448016357421875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.8247655868530273e+01,
                      le:2.2082789611816406e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.2315166473388672e+01,
                      le:1.5593452453613281e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.7766662597656250e+01,
                      le:6.8170361328125000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.3505577087402344e+01,
                      le:7.5489437580108643e-01 }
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
                  - { var:8, quality:1.6551208496093750e+02,
                      le:4.7267291259765625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.6539730834960938e+02,
                      le:5.2697634696960449e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.3276279449462891e+01,
                      le:9.5650053024291992e-01 }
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
                  - { var:2, quality:2.4632553710937500e+03,
                      le:4.0564712524414062e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.5024438476562500e+02,
                      le:3.1348049926757812e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.5694426269531250e+03,
                      le:3.9066778564453125e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5989904785156250e+03,
                      le:2.1631896972656250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.0429197998046875e+03,
                      le:4.5358741283416748e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.2250750732421875e+02,
                      le:2.0692146301269531e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.2623278808593750e+02,
                      le:1.5933026123046875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.7810295104980469e+01,
                      le:3.3126165771484375e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1002969360351562e+02,
                      le:3.8686712646484375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.7764759063720703e+01,
                      le:5.7825982570648193e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.9823320388793945e+01,
                      le:6.4833175659179688e+01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.1723789215087891e+01,
                      le:4.3086516857147217e-01 }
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
                  - { var:8, quality:9.8478204345703125e+02,
                      le:4.1002996826171875e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.8864242553710938e+02,
                      le:3.1877508544921875e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5596757507324219e+02,
                      le:3.8228167724609375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.8412704467773438e+02,
                      le:2.7331744384765625e+02 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6107976074218750e+03,
                      le:2.9036716461181641e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.8516040039062500e+02,
                      le:9.1683667898178101e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.0093037109375000e+03,
                      le:4.7566821289062500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6567087402343750e+03,
                      le:1.0116014480590820e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6777667236328125e+03,
                      le:7.1026141357421875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7153522949218750e+03,
                      le:4.6632366943359375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.6791331787109375e+03,
                      le:1.5182698059082031e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0781610107421875e+03,
                      le:1.7073750305175781e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.0616498565673828e+02,
                      le:2.7847442030906677e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.0903973388671875e+02,
                      le:1.8270706176757812e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.5545251464843750e+02,
                      le:1.6407568359375000e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.0384658813476562e+01,
                      le:4.4498028564453125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.7878643035888672e+01,
                      le:8.1755584716796875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3386550903320312e+01,
                      le:8.0044360351562500e+02 }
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
               splits:
                  - { var:1, quality:4.5479820251464844e+01,
                      le:5.7974047851562500e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.2898422241210938e+01,
                      le:4.1400863647460938e+02 }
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
                  - { var:9, quality:6.9713037109375000e+02,
                      le:4.2261065673828125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.1492398071289062e+02,
                      le:4.5682852172851562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.6510787963867188e+01,
                      le:5.6940368652343750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.8994552612304688e+01,
                      le:2.6755517721176147e-01 }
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
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.9861392211914062e+02,
                      le:3.2581964111328125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.2092721557617188e+02,
                      le:3.0820782470703125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.1202907562255859e+01,
                      le:4.4127282714843750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.1859680175781250e+02,
                      le:4.7903442382812500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.0826989746093750e+02,
                      le:7.1419531106948853e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.9595184326171875e+01,
                      le:9.8337078094482422e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.3643945312500000e+02,
                      le:5.1358288574218750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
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
                  - { var:5, quality:3.2486677246093750e+03,
                      le:1.8323748779296875e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.5950249023437500e+03,
                      le:7.3799285888671875e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8540803222656250e+03,
                      le:4.4858831787109375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8821300048828125e+03,
                      le:3.0984863281250000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1605994873046875e+03,
                      le:1.7792846679687500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.1394250488281250e+02,
                      le:1.7518534851074219e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.1359508514404297e+01,
                      le:2.3908229172229767e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.5658984375000000e+02,
                      le:4.9776052856445312e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2427434082031250e+03,
                      le:4.9388992309570312e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.7497552490234375e+02,
                      le:5.3486120605468750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3776821289062500e+03,
                      le:4.8434942626953125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2955152587890625e+03,
                      le:1.5458905029296875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2952270507812500e+03,
                      le:3.3179492187500000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0516496276855469e+02,
                      le:2.3495010375976562e+02 }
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
                  - { var:1, quality:1.2414162597656250e+03,
                      le:2.9765264892578125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.9564369201660156e+01,
                      le:2.7747650146484375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.7215423583984375e+01,
                      le:3.7449258422851562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.1116632461547852e+01,
                      le:3.5234954833984375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7883024597167969e+02,
                      le:7.9300598144531250e+01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6976911926269531e+02,
                      le:3.3876751708984375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1888823699951172e+02,
                      le:2.3214700317382812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.6305206298828125e+01,
                      le:3.7413653564453125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.5325592041015625e+01,
                      le:9.9832475185394287e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7114654541015625e+03,
                      le:2.3235726928710938e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.3705615234375000e+03,
                      le:6.3449394226074219e+01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.7862454223632812e+02,
                      le:2.7823907470703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.8663494873046875e+02,
                      le:2.5925085449218750e+02 }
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
               splits:
                  - { var:2, quality:2.8155927658081055e+01,
                      le:9.2945686340332031e+01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.8299496459960938e+02,
                      le:7.9927945137023926e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1685264587402344e+02,
                      le:3.8041467285156250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.9895336151123047e+01,
                      le:3.7729296875000000e+02 }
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
               splits:
                  - { var:8, quality:2.0488076782226562e+02,
                      le:5.6166247558593750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.7277600097656250e+02,
                      le:1.3870486450195312e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.5154208374023438e+02,
                      le:7.1896087646484375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.7276034545898438e+02,
                      le:3.6053649902343750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.5145407104492188e+02,
                      le:3.0388476562500000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6705333709716797e+01,
                      le:3.2395159912109375e+02 }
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
                  - { var:8, quality:2.4545286560058594e+02,
                      le:4.7767901611328125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1223149871826172e+02,
                      le:3.7804284667968750e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0849997711181641e+02,
                      le:3.2864688110351562e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6441945800781250e+03,
                      le:1.7218927001953125e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.1510650634765625e+02,
                      le:3.4281326293945312e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1122143554687500e+03,
                      le:1.7302343750000000e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.0295670166015625e+03,
                      le:4.4710833740234375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.3083962402343750e+03,
                      le:3.1037170410156250e+02 }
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
                  - { var:6, quality:1.1391531982421875e+03,
                      le:5.7697021484375000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.8753320312500000e+02,
                      le:6.1997801065444946e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.5732641601562500e+02,
                      le:4.1577087402343750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.8388021850585938e+02,
                      le:7.7506089210510254e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.5017630004882812e+02,
                      le:5.2433508300781250e+02 }
            -
               depth: 7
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
                  - { var:8, quality:3.8768886566162109e+01,
                      le:4.0118383789062500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8095273971557617e+01,
                      le:3.6448083496093750e+02 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.9202151489257812e+02,
                      le:5.5225012207031250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.9951892089843750e+02,
                      le:5.6454689025878906e+01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.7307632446289062e+02,
                      le:4.4170642089843750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.8140502929687500e+01,
                      le:1.5406718444824219e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.7547551269531250e+03,
                      le:5.2665173339843750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.3593872070312500e+02,
                      le:2.3981176757812500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.9301287841796875e+02,
                      le:7.2368973493576050e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6819427490234375e+02,
                      le:2.7216796875000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.1214207458496094e+02,
                      le:6.1882174015045166e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4017672729492188e+02,
                      le:4.1429376220703125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.0561744689941406e+01,
                      le:4.0101214599609375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.7225772094726562e+02,
                      le:2.6365948486328125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.0874439239501953e+01,
                      le:6.7075103759765625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.9186286926269531e+01,
                      le:3.3947143554687500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.7198431396484375e+02,
                      le:7.3099780273437500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.6190774536132812e+02,
                      le:1.3992158508300781e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1391773223876953e+02,
                      le:5.4473388671875000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.0621092987060547e+02,
                      le:1.5757159423828125e+02 }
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
               splits:
                  - { var:3, quality:3.1936016082763672e+01,
                      le:8.7667119503021240e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.6422332763671875e+01,
                      le:4.8086022949218750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0847706298828125e+03,
                      le:4.6825177001953125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.6851135253906250e+03,
                      le:1.7347735595703125e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.4644458007812500e+03,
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
                  - { var:5, quality:2.5147424316406250e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.0154350585937500e+03,
                      le:5.7243890380859375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.4337900390625000e+03,
                      le:1.7602792358398438e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.4215332031250000e+02,
                      le:4.0162286376953125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.2233207702636719e+01,
                      le:4.1462210083007812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.5537818908691406e+01,
                      le:6.8939590454101562e+01 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.5967285156250000e+02,
                      le:3.3759640502929688e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.1492330932617188e+02,
                      le:2.7872009277343750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.1585971069335938e+02,
                      le:4.6370086669921875e+02 }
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
                  - { var:6, quality:7.1247906494140625e+02,
                      le:4.6687744140625000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.5152722167968750e+02,
                      le:3.3883758544921875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5838594436645508e+01,
                      le:9.9440097808837891e-01 }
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
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.5797836914062500e+03,
                      le:2.2847424316406250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1818206787109375e+03,
                      le:2.4086291503906250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1754240722656250e+03,
                      le:1.8185311889648438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:8.6238433837890625e+01,
                      le:3.8981286621093750e+02 }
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
               splits:
                  - { var:4, quality:1.1331822509765625e+03,
                      le:7.7134412527084351e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.2609465789794922e+02,
                      le:5.2689111232757568e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.5590148925781250e+01,
                      le:5.2850842285156250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.2989953613281250e+02,
                      le:3.9786676025390625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.5067761230468750e+02,
                      le:2.2831588745117188e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.6387789916992188e+02,
                      le:6.8170361328125000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.2674493408203125e+02,
                      le:3.8997933959960938e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2799420166015625e+02,
                      le:4.4210211181640625e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1099871826171875e+02,
                      le:2.7206762695312500e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.2629390716552734e+01,
                      le:7.2203326225280762e-01 }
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
                  - { var:6, quality:9.6655700683593750e+01,
                      le:5.3496551513671875e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.9530192565917969e+02,
                      le:7.7340435981750488e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.9411459350585938e+02,
                      le:9.6965479850769043e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.3402229309082031e+01,
                      le:2.6120468139648438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.5798994140625000e+03,
                      le:4.0213909149169922e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.0537493896484375e+02,
                      le:5.3177493810653687e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.4009387969970703e+01,
                      le:2.4472965240478516e+01 }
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
                  - { var:8, quality:2.5157614746093750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0293779296875000e+03,
                      le:1.7347735595703125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.0351947021484375e+03,
                      le:4.1569955444335938e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.3930588378906250e+03,
                      le:3.5510485839843750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2442193603515625e+03,
                      le:2.3198765563964844e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.2538958740234375e+02,
                      le:4.0559835815429688e+02 }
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
                  - { var:7, quality:1.3866989746093750e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.1182141113281250e+02,
                      le:2.6094061279296875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.4118176269531250e+02,
                      le:7.1898419189453125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.1434283447265625e+02,
                      le:1.4293437194824219e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.2738862609863281e+02,
                      le:3.2661407470703125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.1995946884155273e+01,
                      le:8.4903931617736816e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1116632461547852e+01,
                      le:5.6379040527343750e+02 }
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
                  - { var:8, quality:3.9496192932128906e+01,
                      le:4.1121252441406250e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4344559326171875e+03,
                      le:5.4117187500000000e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.3014514160156250e+02,
                      le:5.3486120605468750e+02 }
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
                  - { var:5, quality:6.5248510742187500e+02,
                      le:1.3653906250000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.5581628417968750e+02,
                      le:4.8981341552734375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8790242004394531e+02,
                      le:5.9235693359375000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0408927154541016e+02,
                      le:4.3513226318359375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.7182319641113281e+01,
                      le:5.6161712646484375e+02 }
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
               splits:
                  - { var:2, quality:8.7495681762695312e+01,
                      le:3.9789785766601562e+02 }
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
               value: 3.
               norm_class_idx: 3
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
                  - { var:8, quality:2.6317292480468750e+03,
                      le:1.7591423034667969e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.2596020507812500e+02,
                      le:5.2810668945312500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.9292400360107422e+01,
                      le:9.8440861701965332e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3996274414062500e+03,
                      le:5.7563488769531250e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4596542968750000e+03,
                      le:1.0993762969970703e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.6449685058593750e+03,
                      le:1.6657031250000000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7124610595703125e+03,
                      le:7.4223541259765625e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3776479492187500e+03,
                      le:4.8410336303710938e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3320159912109375e+03,
                      le:1.7280783081054688e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.9992504882812500e+02,
                      le:1.3052761840820312e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.8516510009765625e+02,
                      le:8.2247459888458252e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.7956881713867188e+02,
                      le:3.1954406738281250e+02 }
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
                  - { var:7, quality:3.3402229309082031e+01,
                      le:4.1187542724609375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.0411596679687500e+02,
                      le:4.2619207763671875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7705183410644531e+02,
                      le:9.4148230552673340e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.4774986267089844e+01,
                      le:3.2573178100585938e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6552475585937500e+03,
                      le:2.2319760131835938e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4496479492187500e+03,
                      le:2.4769442749023438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4259263916015625e+03,
                      le:5.6480603027343750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4231916503906250e+03,
                      le:2.8403747558593750e+02 }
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
                  - { var:6, quality:8.4042221069335938e+01,
                      le:5.9847167968750000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.0758613586425781e+01,
                      le:4.9586169433593750e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.4203945922851562e+02,
                      le:2.4181875610351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5104017639160156e+02,
                      le:4.4771380615234375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4703411865234375e+02,
                      le:3.3057913208007812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3683552551269531e+02,
                      le:2.2044824218750000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.2750063323974609e+02,
                      le:6.0610760498046875e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.0577682495117188e+01,
                      le:2.3293124389648438e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.0355251312255859e+01,
                      le:2.9497250366210938e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.2423086547851562e+02,
                      le:3.9582651853561401e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.5475973510742188e+02,
                      le:2.7338491821289062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.8215156555175781e+01,
                      le:4.4886013793945312e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.4079490661621094e+01,
                      le:3.5291098022460938e+02 }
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
                  - { var:8, quality:2.0786750793457031e+02,
                      le:3.7081481933593750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.0355251312255859e+01,
                      le:2.8788732910156250e+02 }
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
               splits:
                  - { var:3, quality:2.0222621154785156e+02,
                      le:8.2176119089126587e-02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2051458740234375e+02,
                      le:7.4673132324218750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0726658935546875e+03,
                      le:5.9395568847656250e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.6944567871093750e+03,
                      le:4.0564720153808594e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0574624023437500e+03,
                      le:3.1347680664062500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.4228500976562500e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.4633410644531250e+02,
                      le:1.7218927001953125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.5634044647216797e+01,
                      le:2.0412759399414062e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.0669035644531250e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.0086519775390625e+03,
                      le:2.4531619262695312e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.9885302734375000e+02,
                      le:3.1690136718750000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.8693511962890625e+02,
                      le:2.5423394775390625e+02 }
            -
               depth: 6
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
                  - { var:0, quality:7.8394981384277344e+01,
                      le:7.9416650390625000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.6756240844726562e+01,
                      le:2.3238572692871094e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.5292396545410156e+01,
                      le:3.4542916870117188e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.6750679016113281e+01,
                      le:2.1642745971679688e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.6583049316406250e+03,
                      le:1.7517009735107422e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3524755859375000e+03,
                      le:5.2612322998046875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.7460186767578125e+02,
                      le:4.6205356717109680e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.3117349243164062e+02,
                      le:3.7137585449218750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.9924249267578125e+02,
                      le:4.4029223632812500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.4572862243652344e+02,
                      le:3.8601531982421875e+02 }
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
                  - { var:5, quality:7.2479528808593750e+02,
                      le:2.1763281250000000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.7267196655273438e+02,
                      le:2.4022030639648438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.6024908447265625e+02,
                      le:3.3589361572265625e+02 }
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
               splits:
                  - { var:8, quality:1.7745794677734375e+02,
                      le:4.0133612060546875e+02 }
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
                  - { var:8, quality:9.7410241699218750e+02,
                      le:4.7946447753906250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.0052923583984375e+02,
                      le:3.9311502075195312e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.2898422241210938e+01,
                      le:2.2180441284179688e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.9461419677734375e+02,
                      le:1.3795495605468750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.7488842773437500e+02,
                      le:6.7496826171875000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0235654296875000e+03,
                      le:2.5247343444824219e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.3368010253906250e+03,
                      le:1.7971093750000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4164382324218750e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0076444091796875e+03,
                      le:2.0403125762939453e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0104301147460938e+03,
                      le:1.0354585647583008e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9387126464843750e+03,
                      le:1.6680541992187500e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1359538574218750e+03,
                      le:4.3318133544921875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5417335205078125e+03,
                      le:4.8587326049804688e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.0431427001953125e+02,
                      le:4.8138418579101562e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.8619854736328125e+02,
                      le:5.4845343017578125e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.6331640625000000e+02,
                      le:4.3325393676757812e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.4318603515625000e+02,
                      le:5.2465185546875000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.3345147705078125e+02,
                      le:1.6095623779296875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1598230743408203e+02,
                      le:1.6176092529296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.5290782928466797e+01,
                      le:2.4027984619140625e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.8118405761718750e+03,
                      le:3.7972867488861084e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.3714326171875000e+03,
                      le:1.5997161865234375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.1546072998046875e+03,
                      le:2.3024884033203125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.1714588165283203e+01,
                      le:4.0667895507812500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.4096797180175781e+02,
                      le:2.8476318359375000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.3505024719238281e+02,
                      le:3.2082134485244751e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.5269638061523438e+02,
                      le:4.0386038208007812e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.6057563781738281e+01,
                      le:4.8003515625000000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.7056365966796875e+01,
                      le:3.2637344360351562e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.9652221679687500e+02,
                      le:1.4670983886718750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.7518341064453125e+02,
                      le:1.1184474945068359e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.3531109619140625e+02,
                      le:9.3675851821899414e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.8442718505859375e+02,
                      le:2.0417813110351562e+02 }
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
                  - { var:6, quality:6.7579162597656250e+01,
                      le:5.2060119628906250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.5842056274414062e+01,
                      le:8.9316055297851562e+01 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.7793556213378906e+01,
                      le:1.4224298095703125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.1116632461547852e+01,
                      le:3.9964572143554688e+02 }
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
                  - { var:0, quality:5.3450065612792969e+01,
                      le:2.7007891845703125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.1699331665039062e+02,
                      le:3.7981497192382812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.5662590026855469e+01,
                      le:5.7701659202575684e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.9793441772460938e+01,
                      le:3.9470074462890625e+02 }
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
                  - { var:3, quality:7.2520797729492188e+01,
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
                  - { var:2, quality:7.0555000305175781e+01,
                      le:2.0831878662109375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.6343097686767578e+01,
                      le:2.2675137329101562e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.3491921997070312e+02,
                      le:5.4473388671875000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.8170150756835938e+02,
                      le:8.7562417984008789e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7269897460937500e+02,
                      le:5.2366540527343750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.2795074462890625e+01,
                      le:8.7837994098663330e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.6422332763671875e+01,
                      le:3.7479147338867188e+02 }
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
                  - { var:9, quality:2.5744050292968750e+03,
                      le:1.0993762969970703e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6189047851562500e+03,
                      le:5.7633972167968750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5504274902343750e+03,
                      le:2.4175405883789062e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.8312268066406250e+02,
                      le:7.6548309326171875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.7846044921875000e+02,
                      le:5.3398248291015625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.5523645019531250e+02,
                      le:3.3016149902343750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.5457420349121094e+01,
                      le:6.3510072231292725e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.3703697204589844e+01,
                      le:5.3731872558593750e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.2204990386962891e+01,
                      le:1.4618905639648438e+02 }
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
                  - { var:4, quality:2.1772326660156250e+03,
                      le:1.6044250130653381e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.9811645507812500e+02,
                      le:4.3744738769531250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.7590252685546875e+02,
                      le:3.9587915039062500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.2324813842773438e+02,
                      le:3.2839715576171875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.8639471435546875e+02,
                      le:4.7593786621093750e+02 }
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
               splits:
                  - { var:5, quality:1.8502464599609375e+03,
                      le:7.4221351623535156e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.4250316162109375e+03,
                      le:4.9517791748046875e+02 }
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
                  - { var:5, quality:8.4996746826171875e+02,
                      le:2.1679614257812500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.1739910888671875e+02,
                      le:4.0157159423828125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.9293341064453125e+02,
                      le:4.2899365234375000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0902929687500000e+02,
                      le:3.6186956787109375e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.7050201416015625e+02,
                      le:1.9594647216796875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.6931970214843750e+02,
                      le:3.7463180541992188e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.5858862304687500e+02,
                      le:2.9136884212493896e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.6134506225585938e+02,
                      le:2.8314685058593750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.7515560913085938e+02,
                      le:2.3718435668945312e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1304818725585938e+02,
                      le:3.3189978027343750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.6204364013671875e+02,
                      le:4.2330050659179688e+02 }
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
                  - { var:1, quality:1.2823580932617188e+02,
                      le:3.7479147338867188e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.6006872558593750e+02,
                      le:5.5305560302734375e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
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
                  - { var:2, quality:2.6069440917968750e+03,
                      le:4.0393451690673828e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.1775433349609375e+02,
                      le:3.3844394683837891e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.9153443908691406e+02,
                      le:3.4597953796386719e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.8785874938964844e+02,
                      le:3.5423191070556641e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.6575162887573242e+01,
                      le:3.2683377075195312e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3636835937500000e+03,
                      le:1.2664095306396484e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.3285219726562500e+03,
                      le:3.5132812500000000e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0723751220703125e+03,
                      le:3.0881311035156250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.2159692382812500e+02,
                      le:4.4653759765625000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.1251739501953125e+02,
                      le:5.3747528076171875e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.0545891113281250e+03,
                      le:8.0117156982421875e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0356617431640625e+03,
                      le:3.5532992553710938e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.7797540283203125e+02,
                      le:7.7822732925415039e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.2061967849731445e+01,
                      le:1.3857968139648438e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.0493652343750000e+02,
                      le:4.2540759277343750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.2861709594726562e+01,
                      le:1.9374920654296875e+02 }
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
               splits:
                  - { var:5, quality:1.8274617004394531e+02,
                      le:2.7722344970703125e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7396655273437500e+02,
                      le:4.3625704956054688e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8621914062500000e+03,
                      le:4.6923004150390625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8818468017578125e+03,
                      le:2.2858593750000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8569836425781250e+03,
                      le:3.2279583740234375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7939366455078125e+03,
                      le:1.0287477970123291e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.7930524902343750e+03,
                      le:8.0376531982421875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7760036621093750e+03,
                      le:2.1451718139648438e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.6631269454956055e+01,
                      le:5.6868347167968750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.0355251312255859e+01,
                      le:4.1130517578125000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.2933215332031250e+02,
                      le:3.8090716552734375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.9795141601562500e+02,
                      le:2.8558905029296875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.7074832916259766e+01,
                      le:4.0532708740234375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.8889034271240234e+01,
                      le:7.1218895912170410e-01 }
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
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.2646691894531250e+02,
                      le:4.5351647949218750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.1557641601562500e+02,
                      le:3.2633035278320312e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.1716381835937500e+02,
                      le:4.1759790039062500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.2634580993652344e+02,
                      le:7.4410849809646606e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.6323257446289062e+01,
                      le:2.4293357849121094e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.5247271728515625e+02,
                      le:5.0269555664062500e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.3030498504638672e+01,
                      le:3.8654864501953125e+02 }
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
                  - { var:1, quality:1.4190220642089844e+02,
                      le:6.5528015136718750e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.4526293945312500e+03,
                      le:4.0551483154296875e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.6011840820312500e+02,
                      le:3.1228045654296875e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.1377756347656250e+03,
                      le:6.6719079017639160e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8523077392578125e+03,
                      le:5.7634130859375000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.3818591308593750e+03,
                      le:3.5815947055816650e+00 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.4923232421875000e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.5329998779296875e+02,
                      le:1.4434317016601562e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.1771356201171875e+02,
                      le:5.3297495841979980e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.7825607299804688e+02,
                      le:3.4660357666015625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5992260742187500e+02,
                      le:2.8975000000000000e+02 }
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
                  - { var:6, quality:8.0266802978515625e+02,
                      le:4.1213912963867188e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.6054370117187500e+02,
                      le:3.4229318237304688e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1275272369384766e+02,
                      le:1.5895312500000000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.6843608856201172e+01,
                      le:3.3004278564453125e+02 }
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
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.3685778808593750e+02,
                      le:2.2718594360351562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.8689352416992188e+02,
                      le:6.0832006835937500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.5254382324218750e+02,
                      le:1.1722728729248047e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.2584297180175781e+01,
                      le:1.2578290557861328e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1889639282226562e+02,
                      le:5.3181848144531250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.4249885559082031e+01,
                      le:3.0273138427734375e+02 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:9.5190783691406250e+02,
                      le:1.2186462402343750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.9961706542968750e+02,
                      le:4.1961270141601562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.7014105224609375e+02,
                      le:4.8310290527343750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.9341589355468750e+02,
                      le:7.5814941406250000e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.8465572357177734e+01,
                      le:2.5906842041015625e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.5353668212890625e+01,
                      le:2.1204663085937500e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3923832702636719e+02,
                      le:5.7720446777343750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.7020378112792969e+01,
                      le:6.3738677978515625e+02 }
            -
               depth: 6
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
                  - { var:8, quality:6.4598779296875000e+02,
                      le:1.8270706176757812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.3343504333496094e+02,
                      le:3.4291226196289062e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.0412030029296875e+02,
                      le:4.6552401733398438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.0372610473632812e+02,
                      le:3.5093478393554688e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8798294067382812e+02,
                      le:7.0592689514160156e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0370771026611328e+02,
                      le:3.0460278320312500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5296070861816406e+02,
                      le:1.9907208251953125e+02 }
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
               splits:
                  - { var:9, quality:3.3955743408203125e+02,
                      le:2.7513885498046875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.1584967041015625e+02,
                      le:9.9898457527160645e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.2794241333007812e+02,
                      le:4.0115191650390625e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1936016082763672e+01,
                      le:4.1248309326171875e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.8355355834960938e+02,
                      le:7.1847497558593750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6832353210449219e+02,
                      le:4.5882824707031250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.0041806030273438e+02,
                      le:4.7492575073242188e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.5450172424316406e+01,
                      le:4.2557904052734375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.8889034271240234e+01,
                      le:3.0584597778320312e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.7850558471679688e+02,
                      le:1.4470307922363281e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.4256542205810547e+01,
                      le:4.9305743408203125e+02 }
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
                  - { var:5, quality:2.6783190917968750e+02,
                      le:3.1727655029296875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.2285795593261719e+02,
                      le:7.9281738281250000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.0355251312255859e+01,
                      le:4.9533505249023438e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.7265708923339844e+01,
                      le:5.5384301757812500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.6953847885131836e+01,
                      le:3.3590856933593750e+02 }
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
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.5318364257812500e+03,
                      le:8.1619155883789062e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.2765216064453125e+02,
                      le:2.6837840676307678e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.8018775939941406e+01,
                      le:3.2746154785156250e+02 }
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
                  - { var:5, quality:2.6202387695312500e+03,
                      le:3.8987915039062500e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.7346439208984375e+03,
                      le:1.8326072692871094e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.4902832031250000e+03,
                      le:2.7435919189453125e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.4519073486328125e+03,
                      le:1.2726116180419922e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.7676834106445312e+01,
                      le:1.1353124618530273e+01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.8949223632812500e+03,
                      le:1.2183193206787109e+01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.0678283691406250e+03,
                      le:2.0381263732910156e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.0861591796875000e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.1917388916015625e+02,
                      le:3.1069586181640625e+02 }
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
                  - { var:8, quality:1.8164206542968750e+03,
                      le:5.0995178222656250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.8217301025390625e+03,
                      le:1.0516359806060791e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.8124464111328125e+03,
                      le:9.1090319824218750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.8170814208984375e+03,
                      le:4.4412493896484375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.8010125732421875e+03,
                      le:1.7266229248046875e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.1723789215087891e+01,
                      le:2.4148445129394531e+02 }
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 10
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
               splits:
                  - { var:7, quality:3.9496192932128906e+01,
                      le:4.0149182128906250e+02 }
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
               splits:
                  - { var:9, quality:1.0748332214355469e+02,
                      le:3.9111734008789062e+02 }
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
                  - { var:6, quality:8.0219793701171875e+02,
                      le:5.2612322998046875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.2294259643554688e+02,
                      le:3.9131402587890625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.6732592773437500e+02,
                      le:3.6629382324218750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.4485473632812500e+02,
                      le:2.1440780639648438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.9845302581787109e+01,
                      le:3.7804199218750000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.2959297180175781e+02,
                      le:8.0586041259765625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.0334515380859375e+02,
                      le:3.0283915996551514e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.8029975891113281e+01,
                      le:3.9877655029296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.7478279113769531e+01,
                      le:3.0330310058593750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.4009387969970703e+01,
                      le:4.6189685058593750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.5905310058593750e+02,
                      le:7.5790368652343750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.5452349853515625e+02,
                      le:6.2408081054687500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.0959481811523438e+02,
                      le:4.5652572631835938e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0355251312255859e+01,
                      le:5.6797937011718750e+02 }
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
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:7.2898422241210938e+01,
                      le:7.4657142162322998e-01 }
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
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.5594682617187500e+03,
                      le:8.1619140625000000e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.8760192871093750e+02,
                      le:9.1544371843338013e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.9361279296875000e+02,
                      le:3.1347680664062500e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.0728247070312500e+03,
                      le:1.6936627197265625e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1286356201171875e+03,
                      le:1.9958795166015625e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.2847998046875000e+02,
                      le:2.0615252685546875e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.0337030029296875e+02,
                      le:3.8047207641601562e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.7025482177734375e+02,
                      le:6.9208765029907227e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.5778009033203125e+02,
                      le:3.9411694335937500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.2349399566650391e+01,
                      le:1.3659600830078125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5108947753906250e+01,
                      le:3.5151422119140625e+02 }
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
                  - { var:7, quality:2.6575162887573242e+01,
                      le:3.4609350585937500e+02 }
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
                  - { var:8, quality:6.6056750488281250e+02,
                      le:5.7281506347656250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.0922201538085938e+02,
                      le:4.2805950927734375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.2872935485839844e+02,
                      le:2.7972186279296875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.9014987945556641e+01,
                      le:6.6331459045410156e+01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7765214843750000e+03,
                      le:2.1151406860351562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.8216037597656250e+03,
                      le:3.7028070068359375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.1089923095703125e+02,
                      le:3.1114123535156250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.0996542358398438e+02,
                      le:1.5970883178710938e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.0966688156127930e+01,
                      le:1.5510685729980469e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.8545379638671875e+03,
                      le:3.5201560974121094e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.1157559204101562e+02,
                      le:5.3747528076171875e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.5911267089843750e+03,
                      le:1.0287477970123291e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5846009521484375e+03,
                      le:4.4786419677734375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.5899305419921875e+03,
                      le:7.6595996093750000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6615438232421875e+03,
                      le:5.0970880126953125e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6113554687500000e+03,
                      le:3.1457476806640625e+02 }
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
               splits:
                  - { var:2, quality:8.7007888793945312e+01,
                      le:2.7790515136718750e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.6800045013427734e+01,
                      le:4.1898614501953125e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.0229297637939453e+01,
                      le:2.8992346191406250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.1786511230468750e+02,
                      le:2.4025634765625000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.4913394165039062e+02,
                      le:8.7431681156158447e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1716162109375000e+02,
                      le:5.3476843261718750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7054882812500000e+02,
                      le:5.8074816894531250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.0105413818359375e+02,
                      le:3.2559326171875000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.6750679016113281e+01,
                      le:2.1864843750000000e+02 }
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
               splits:
                  - { var:6, quality:2.7117074584960938e+02,
                      le:5.3773571777343750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.7019192504882812e+02,
                      le:3.5796374082565308e-01 }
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
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0471988677978516e+02,
                      le:7.7311828613281250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.5197236633300781e+02,
                      le:2.2955000305175781e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.4163612365722656e+01,
                      le:1.6001023864746094e+02 }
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
                  - { var:7, quality:2.5358909606933594e+02,
                      le:4.5652572631835938e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.4471569061279297e+01,
                      le:2.8665469360351562e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.4152036666870117e+01,
                      le:2.6298120117187500e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.0363685607910156e+01,
                      le:3.8727447509765625e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.3243209838867188e+02,
                      le:4.3083978271484375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3821426391601562e+02,
                      le:3.8802819824218750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.6382072753906250e+03,
                      le:4.0551452636718750e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.7930310058593750e+02,
                      le:7.3230242729187012e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8969168090820312e+02,
                      le:3.2865682983398438e+02 }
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
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.0681372070312500e+03,
                      le:4.3877532958984375e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3549694824218750e+03,
                      le:3.8987335205078125e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.7273797607421875e+02,
                      le:3.6788299560546875e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.0212933349609375e+02,
                      le:4.9129046630859375e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.5259020996093750e+02,
                      le:3.0721121215820312e+02 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.3962786865234375e+02,
                      le:1.9500973510742188e+02 }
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
                  - { var:4, quality:6.5997320556640625e+02,
                      le:2.1265585720539093e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:6.5046398925781250e+02,
                      le:7.7224147319793701e-01 }
            -
               depth: 5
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
                  - { var:8, quality:1.8189498291015625e+03,
                      le:1.7792846679687500e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.1104699707031250e+02,
                      le:1.0354585647583008e+00 }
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
                  - { var:6, quality:1.2507197265625000e+03,
                      le:4.1186926269531250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2258994140625000e+03,
                      le:3.7281552124023438e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7182971191406250e+02,
                      le:2.3198765563964844e+02 }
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
               splits:
                  - { var:5, quality:8.3599475097656250e+02,
                      le:3.2187969970703125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.9014987945556641e+01,
                      le:5.8482183837890625e+02 }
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
                  - { var:8, quality:1.1324194335937500e+03,
                      le:5.7302075195312500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.1857202148437500e+02,
                      le:1.0176626443862915e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0045646972656250e+03,
                      le:2.2074633789062500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.4755883789062500e+02,
                      le:1.4581732177734375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.0860511779785156e+01,
                      le:2.7086737751960754e-01 }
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
               splits:
                  - { var:2, quality:7.5095233154296875e+02,
                      le:4.0362237548828125e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.3903656005859375e+02,
                      le:2.2476808726787567e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.3198339843750000e+02,
                      le:1.9011700439453125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6215869140625000e+02,
                      le:3.3093576049804688e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.3408020019531250e+01,
                      le:1.4123767089843750e+02 }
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
                  - { var:8, quality:1.3719470214843750e+02,
                      le:4.7767901611328125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.7473449707031250e+01,
                      le:3.9116824340820312e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1375049591064453e+02,
                      le:7.7846870422363281e+01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.4733038330078125e+02,
                      le:3.0919732666015625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:9.0804946899414062e+01,
                      le:4.8802670288085938e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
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
                  - { var:0, quality:2.5756694335937500e+03,
                      le:8.1619140625000000e+01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.2092108154296875e+02,
                      le:1.2444496154785156e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4407646484375000e+03,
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
                  - { var:9, quality:2.2113542480468750e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2817585449218750e+03,
                      le:3.9786676025390625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6135270996093750e+03,
                      le:3.3280706787109375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.7319927978515625e+02,
                      le:3.6672717285156250e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4852617187500000e+03,
                      le:5.3320312500000000e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.6473779296875000e+02,
                      le:3.6190435791015625e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.3269671630859375e+02,
                      le:5.0558963012695312e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.6356237792968750e+02,
                      le:5.3486120605468750e+02 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0916145019531250e+03,
                      le:4.7767901611328125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.7725396728515625e+02,
                      le:5.3135375976562500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8413459777832031e+02,
                      le:3.3824072265625000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.6328002929687500e+02,
                      le:1.0662813568115234e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2296842193603516e+02,
                      le:7.5621838378906250e+02 }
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
               splits:
                  - { var:7, quality:7.7644927978515625e+01,
                      le:4.3391461181640625e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.4967138671875000e+02,
                      le:4.3922961425781250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.1120983886718750e+02,
                      le:7.6487176513671875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.2205139160156250e+02,
                      le:1.0385206937789917e+00 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.9055351257324219e+01,
                      le:4.7312634277343750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.4031353759765625e+02,
                      le:5.3296630859375000e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8005900573730469e+02,
                      le:5.2612322998046875e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4641540527343750e+02,
                      le:6.6712272644042969e+01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.2656805419921875e+02,
                      le:1.3427978515625000e+02 }
            -
               depth: 8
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6429003906250000e+03,
                      le:1.7792846679687500e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.7282037353515625e+02,
                      le:1.0354585647583008e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.8876936035156250e+03,
                      le:1.6287344360351562e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9941447753906250e+03,
                      le:1.6964143371582031e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9620438232421875e+03,
                      le:4.4932565307617188e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5252408447265625e+03,
                      le:8.0469558715820312e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.5923883056640625e+02,
                      le:4.0218804931640625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.4033443450927734e+01,
                      le:3.3771261596679688e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.6189215087890625e+02,
                      le:3.6945913696289062e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.9828088378906250e+02,
                      le:4.6890350341796875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.6068548583984375e+02,
                      le:1.0347597599029541e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.6491052246093750e+02,
                      le:5.3421875000000000e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.2938720703125000e+02,
                      le:5.3486120605468750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.4911746978759766e+01,
                      le:2.4801220703125000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7074615478515625e+03,
                      le:2.2319760131835938e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3896048583984375e+03,
                      le:2.8403747558593750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3758239746093750e+03,
                      le:5.6511120605468750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3516575927734375e+03,
                      le:2.4932748413085938e+02 }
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
                  - { var:8, quality:8.4030677795410156e+01,
                      le:3.4252026367187500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.5587896728515625e+02,
                      le:7.9953294992446899e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.3987359619140625e+02,
                      le:4.2607281494140625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3344218444824219e+02,
                      le:3.7787414550781250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.5518852233886719e+01,
                      le:2.6690539717674255e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.0808670043945312e+01,
                      le:2.5251272583007812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.9843002319335938e+01,
                      le:7.7057838439941406e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.8788232421875000e+02,
                      le:5.4372607421875000e+02 }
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
                  - { var:9, quality:2.7106283569335938e+02,
                      le:3.7769100952148438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.9512333679199219e+02,
                      le:7.4979199218750000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.1397555541992188e+02,
                      le:3.8138937377929688e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.8066886901855469e+01,
                      le:4.2108721923828125e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.7699691772460938e+01,
                      le:4.5253753662109375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.9666656494140625e+01,
                      le:9.6611356735229492e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.2061967849731445e+01,
                      le:9.8389279842376709e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.4424041748046875e+01,
                      le:3.5291098022460938e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9390399932861328e+01,
                      le:2.0988281250000000e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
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
                  - { var:8, quality:1.3580824279785156e+02,
                      le:4.0465332031250000e+02 }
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
                  - { var:5, quality:3.0172353515625000e+03,
                      le:1.6674687194824219e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.5297619628906250e+03,
                      le:7.3787498474121094e+01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9788189697265625e+03,
                      le:5.7243890380859375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8765087890625000e+03,
                      le:1.3964788818359375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2949663085937500e+03,
                      le:1.2738257598876953e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.9784368896484375e+02,
                      le:1.2309257507324219e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0129616699218750e+03,
                      le:2.6188925170898438e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.2478186035156250e+02,
                      le:2.8604901123046875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.7855316162109375e+02,
                      le:3.8134967041015625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.2599277343750000e+03,
                      le:1.4096237182617188e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.4130445556640625e+03,
                      le:3.7641253662109375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3061794433593750e+03,
                      le:4.3068701171875000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.3095062255859375e+03,
                      le:5.1095501708984375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.3165311279296875e+03,
                      le:1.0237736701965332e+00 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.4489349365234375e+03,
                      le:9.6823972463607788e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.4916766357421875e+02,
                      le:2.1669860839843750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1281771850585938e+02,
                      le:4.0157159423828125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.2694718933105469e+02,
                      le:4.3186712646484375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.9896997070312500e+02,
                      le:4.0173648071289062e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.0887548828125000e+02,
                      le:5.1886450195312500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.7644915771484375e+02,
                      le:3.7804284667968750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.4971585083007812e+02,
                      le:4.4029223632812500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.3585995483398438e+02,
                      le:3.1349340820312500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.3663772583007812e+02,
                      le:2.8000073242187500e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.1900556564331055e+01,
                      le:5.6592279052734375e+02 }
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
                  - { var:0, quality:2.1472401428222656e+02,
                      le:6.7707250976562500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.9401538848876953e+01,
                      le:5.0093646240234375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.9141765594482422e+01,
                      le:7.3090887451171875e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.6736950683593750e+02,
                      le:5.9702661132812500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.6046054077148438e+02,
                      le:4.5567868041992188e+02 }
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
                  - { var:4, quality:2.5842056274414062e+01,
                      le:4.9136006832122803e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.0999700927734375e+02,
                      le:2.6694096624851227e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.4747802734375000e+02,
                      le:4.5804281616210938e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.9622142791748047e+01,
                      le:4.7735266113281250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.4238685607910156e+01,
                      le:2.8761709594726562e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.0821428222656250e+03,
                      le:1.8525640869140625e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.3258554687500000e+03,
                      le:4.5028771972656250e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.7023593750000000e+03,
                      le:3.6896282958984375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1785129394531250e+03,
                      le:2.1681134033203125e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.8948840332031250e+02,
                      le:1.4343014526367188e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.6588548583984375e+03,
                      le:6.0995349121093750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6089082031250000e+03,
                      le:4.1119824218750000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.6086418457031250e+03,
                      le:3.3804580688476562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.4606628417968750e+02,
                      le:5.3731872558593750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.9517864227294922e+01,
                      le:3.3182415771484375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.3269092559814453e+01,
                      le:3.4779614257812500e+02 }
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
               splits:
                  - { var:2, quality:6.1683782958984375e+02,
                      le:3.9859741210937500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.1595745849609375e+02,
                      le:1.8259062194824219e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.1891546630859375e+02,
                      le:1.0385206937789917e+00 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.5311683654785156e+01,
                      le:9.2306780815124512e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.4310852050781250e+01,
                      le:3.5702688598632812e+02 }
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
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.0208035278320312e+03,
                      le:3.8163946533203125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0025710449218750e+03,
                      le:5.3486120605468750e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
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
                  - { var:4, quality:1.5332049560546875e+03,
                      le:1.6089317202568054e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.7493243408203125e+02,
                      le:1.4778182983398438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.3389629364013672e+01,
                      le:3.2686563110351562e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.5854286193847656e+01,
                      le:4.0549902343750000e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.5458465576171875e+02,
                      le:3.5003817749023438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.6262567138671875e+02,
                      le:3.3293902587890625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.4509698486328125e+02,
                      le:4.2170364379882812e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1064553833007812e+02,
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
                  - { var:5, quality:1.2438170623779297e+02,
                      le:2.8269061279296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.2033462524414062e+02,
                      le:5.2294152832031250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.7780227661132812e+01,
                      le:3.8984233140945435e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.0229297637939453e+01,
                      le:3.0154656982421875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.8345602416992188e+02,
                      le:2.0152986145019531e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.8209872436523438e+02,
                      le:3.0522323608398438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:9.1695129394531250e+01,
                      le:3.1158363819122314e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.9534973144531250e+01,
                      le:5.4342639160156250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.4845840454101562e+01,
                      le:3.6317648315429688e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
