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
                  - { var:5, quality:1.4470212402343750e+03,
                      le:2.1618750000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1843928222656250e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.8474664306640625e+02,
                      le:3.1519030761718750e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.4123339843750000e+02,
                      le:1.2460028076171875e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1250164794921875e+03,
                      le:4.5935534667968750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.4720141601562500e+02,
                      le:1.5760490894317627e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.0236242675781250e+02,
                      le:2.1165625000000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.7254864501953125e+02,
                      le:5.1275146484375000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.4938256835937500e+02,
                      le:1.1648377685546875e+03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.4619079589843750e+02,
                      le:4.4184362792968750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.4896720886230469e+01,
                      le:2.4975720214843750e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.2527282714843750e+01,
                      le:4.5735812377929688e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.0963816070556641e+02,
                      le:4.0966979980468750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.2122875213623047e+01,
                      le:4.8426873779296875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.4457103729248047e+01,
                      le:6.0062054443359375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.0975059509277344e+01,
                      le:1.6056973266601562e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.2517694091796875e+02,
                      le:8.0316027832031250e+02 }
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
                  - { var:3, quality:6.9147644042968750e+02,
                      le:7.5135147571563721e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.1917535400390625e+02,
                      le:4.9001190185546875e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.2589453125000000e+02,
                      le:2.7967498779296875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.8489514160156250e+02,
                      le:2.0442706298828125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.0229297637939453e+01,
                      le:3.6527868652343750e+02 }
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
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9175346374511719e+02,
                      le:3.8258447265625000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.7206375122070312e+01,
                      le:3.9445233345031738e-01 }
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
                  - { var:4, quality:1.9643861389160156e+02,
                      le:1.6980725526809692e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.7819105529785156e+02,
                      le:5.2861901855468750e+02 }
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
                  - { var:6, quality:8.6667106628417969e+01,
                      le:5.1336962890625000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.2453646850585938e+02,
                      le:2.8798071289062500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.3210258483886719e+01,
                      le:4.3201861572265625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1116632461547852e+01,
                      le:5.2617517089843750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1871722412109375e+02,
                      le:3.4382580566406250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.1068179321289062e+02,
                      le:4.7252212524414062e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4276834106445312e+02,
                      le:4.1592565917968750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3958833312988281e+02,
                      le:4.4577990722656250e+02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2424014892578125e+03,
                      le:1.6814187622070312e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.0298269653320312e+02,
                      le:1.4298016357421875e+02 }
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
                  - { var:8, quality:1.3221506347656250e+03,
                      le:2.3327651977539062e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.2201947021484375e+02,
                      le:3.9411035156250000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.1856964111328125e+02,
                      le:5.3963818359375000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.5280242919921875e+01,
                      le:6.1816174316406250e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2934566650390625e+03,
                      le:2.1721875000000000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.8824212646484375e+02,
                      le:4.4975677490234375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.3832849121093750e+02,
                      le:4.0833685302734375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.7885827636718750e+02,
                      le:2.1681134033203125e+02 }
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
                  - { var:8, quality:2.9744738769531250e+02,
                      le:3.4015454101562500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:6.2466770172119141e+01,
                      le:5.1745599508285522e-01 }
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
                  - { var:1, quality:4.7285528564453125e+02,
                      le:6.1735375976562500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.5487249755859375e+02,
                      le:5.1526507568359375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.8360583496093750e+02,
                      le:3.7081481933593750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.7117834472656250e+02,
                      le:2.8746939086914062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.3170166015625000e+01,
                      le:1.4661470651626587e+00 }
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
                  - { var:9, quality:3.5427441406250000e+02,
                      le:3.4095913696289062e+02 }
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
                  - { var:6, quality:2.7700814819335938e+02,
                      le:5.4473388671875000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.8500918579101562e+02,
                      le:1.3260864257812500e+03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.0103347778320312e+01,
                      le:8.6497631835937500e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.0909765625000000e+02,
                      le:4.5567868041992188e+02 }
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
                  - { var:7, quality:1.2882668457031250e+03,
                      le:1.6814187622070312e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.7742178344726562e+02,
                      le:3.3175457763671875e+02 }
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
                  - { var:5, quality:1.2542691650390625e+03,
                      le:2.1564999389648438e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.6026666259765625e+02,
                      le:3.4956253051757812e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.3757672119140625e+02,
                      le:3.7843920898437500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.4146008300781250e+02,
                      le:3.3718933105468750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.3134204101562500e+02,
                      le:-1.3343750000000000e+01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.2291406250000000e+02,
                      le:3.3808996582031250e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.6694786071777344e+02,
                      le:1.4245328307151794e-01 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.5569714355468750e+02,
                      le:4.8660137939453125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.1553399658203125e+02,
                      le:3.6170654296875000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3767590332031250e+02,
                      le:2.8095257568359375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.5459777832031250e+01,
                      le:1.4523657226562500e+02 }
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
                  - { var:9, quality:8.5377972412109375e+02,
                      le:4.1384088134765625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.9931890869140625e+02,
                      le:5.0520483398437500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.6664941406250000e+02,
                      le:1.6088125610351562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4366809082031250e+02,
                      le:5.1517004394531250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.3809810638427734e+01,
                      le:5.4971044921875000e+02 }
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
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.9757737731933594e+02,
                      le:3.0025024414062500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.3565353393554688e+02,
                      le:5.7236560058593750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.5201165771484375e+02,
                      le:2.3851727294921875e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.1226098632812500e+02,
                      le:3.4122619628906250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5650494384765625e+02,
                      le:1.3253054199218750e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7569465637207031e+02,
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
                  - { var:5, quality:1.6275866699218750e+02, le:322. }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.4857044219970703e+01,
                      le:2.9177343750000000e+02 }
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
                  - { var:9, quality:3.3402229309082031e+01,
                      le:3.3669400024414062e+02 }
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
                  - { var:1, quality:4.2993710327148438e+02,
                      le:5.0783557128906250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4519813537597656e+02,
                      le:3.0725622558593750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0022174835205078e+02,
                      le:4.6079083251953125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:9.8814201354980469e+01,
                      le:4.4287805175781250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.8625930786132812e+01,
                      le:3.9272113037109375e+02 }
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
                  - { var:9, quality:9.9968147277832031e+01,
                      le:3.7512011718750000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.0229297637939453e+01,
                      le:3.5045623779296875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3146159667968750e+03,
                      le:3.9469012451171875e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.6895819091796875e+02,
                      le:2.1635000610351562e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.9487719726562500e+02,
                      le:3.0608843994140625e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.4626721191406250e+02,
                      le:3.1490975952148438e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.4483834838867188e+02,
                      le:3.6868130493164062e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2271295166015625e+02,
                      le:3.1247644042968750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.6146752929687500e+02,
                      le:3.7572656250000000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2603679199218750e+03,
                      le:4.2837725830078125e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.1023681640625000e+02,
                      le:7.6122939586639404e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.9732781982421875e+02,
                      le:2.6060000610351562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.9667352294921875e+02,
                      le:3.9641653442382812e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.9455377197265625e+02,
                      le:3.4447698974609375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9404093933105469e+02,
                      le:1.6640092468261719e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2693180084228516e+01,
                      le:1.6014328002929688e+02 }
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
                  - { var:8, quality:1.8278279113769531e+02,
                      le:2.0867955017089844e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.0151458740234375e+01,
                      le:1.9424649047851562e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.7980751037597656e+02,
                      le:9.0667822265625000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.5319830322265625e+02,
                      le:2.4102526855468750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.8640895843505859e+01,
                      le:7.8759986162185669e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.4896720886230469e+01,
                      le:3.2943376898765564e-01 }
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
                  - { var:8, quality:1.3638188171386719e+02,
                      le:3.1116351318359375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.9414133071899414e+01,
                      le:4.1225903320312500e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.3329864501953125e+02,
                      le:5.7135864257812500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.2002050781250000e+02,
                      le:6.2392156982421875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.1212023925781250e+02,
                      le:5.2398144531250000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0825214385986328e+02,
                      le:2.9483642578125000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.7182319641113281e+01,
                      le:4.6148080444335938e+02 }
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
                  - { var:1, quality:9.6816162109375000e+01,
                      le:1.0496616210937500e+03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.5590148925781250e+01,
                      le:4.5610302734375000e+02 }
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
                  - { var:7, quality:5.4197467041015625e+02,
                      le:4.3180218505859375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.3952752685546875e+02,
                      le:2.5555221557617188e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.7411465454101562e+02,
                      le:2.8840625000000000e+02 }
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
                  - { var:8, quality:9.7159713745117188e+01,
                      le:4.3640728759765625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0355291748046875e+02,
                      le:4.8029089355468750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.4033443450927734e+01,
                      le:1.4808749389648438e+02 }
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
                  - { var:5, quality:5.5838488769531250e+02,
                      le:2.5435000610351562e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4918107910156250e+03,
                      le:2.0695623779296875e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.1449180908203125e+03,
                      le:1.7545033264160156e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.7405517578125000e+02,
                      le:3.3175457763671875e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1286408691406250e+03,
                      le:3.9034039306640625e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.7114953613281250e+02,
                      le:2.1878747558593750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0027246093750000e+03,
                      le:3.3481246948242188e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.2929293823242188e+02,
                      le:3.2229190063476562e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.2684640502929688e+02,
                      le:4.7721844482421875e+02 }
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
                  - { var:1, quality:2.5876920700073242e+01,
                      le:4.5738745117187500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.1509594726562500e+02,
                      le:4.1943109130859375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.4442443847656250e+02,
                      le:3.4281326293945312e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.6984967041015625e+02,
                      le:5.0520483398437500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.6060226440429688e+02,
                      le:1.6447329711914062e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5723980712890625e+02,
                      le:2.1888421630859375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.8633926391601562e+01,
                      le:4.5683093261718750e+02 }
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
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4542788696289062e+02,
                      le:1.4216874694824219e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.9291137695312500e+01,
                      le:5.2837878417968750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.1067989349365234e+01,
                      le:4.3761724853515625e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.2125402832031250e+02,
                      le:2.6713073730468750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.0199548339843750e+02,
                      le:2.8155752563476562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.9375646972656250e+02,
                      le:5.0800842285156250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.3116970825195312e+02,
                      le:2.4280369567871094e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.9893096923828125e+01,
                      le:1.6795843505859375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.7364351272583008e+01,
                      le:4.7357070922851562e+02 }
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
                  - { var:8, quality:6.0506229400634766e+01,
                      le:4.0133612060546875e+02 }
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
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.6680072021484375e+02,
                      le:4.5584344482421875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8634953308105469e+02,
                      le:5.5794879150390625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.8847938537597656e+02,
                      le:5.4342639160156250e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:9.8625930786132812e+01,
                      le:3.0437028408050537e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4684475097656250e+03,
                      le:1.6177499389648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0534351806640625e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.8178448486328125e+02,
                      le:3.1637207031250000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.9453323364257812e+02,
                      le:4.3376868963241577e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.0274514770507812e+02,
                      le:1.6907907104492188e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.5449395751953125e+02,
                      le:1.2272021770477295e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.9610210418701172e+01,
                      le:1.3926089477539062e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.6830369567871094e+02,
                      le:1.7092112302780151e+00 }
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
                  - { var:7, quality:2.3850199890136719e+02,
                      le:4.0272955322265625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5144471740722656e+02,
                      le:3.3105450439453125e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.3705369567871094e+02,
                      le:5.2997509765625000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0257572174072266e+01,
                      le:6.9925238037109375e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.7849761962890625e+02,
                      le:3.5011746215820312e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.2701354980468750e+02,
                      le:1.0722620487213135e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8608499145507812e+02,
                      le:1.1434375000000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.5280242919921875e+01,
                      le:4.5967001342773438e+02 }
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
                  - { var:5, quality:3.9089157104492188e+02,
                      le:1.6037500000000000e+02 }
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
                  - { var:5, quality:2.8001303100585938e+02,
                      le:7.0206253051757812e+01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.0285452270507812e+02,
                      le:3.8289495849609375e+02 }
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
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:8.1961804199218750e+02,
                      le:5.1119073486328125e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.9678149414062500e+02,
                      le:2.1483749389648438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.0067364501953125e+02,
                      le:1.4489426612854004e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.3111109924316406e+02,
                      le:3.9045187377929688e+02 }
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
                  - { var:9, quality:1.0100175476074219e+02,
                      le:3.9077862548828125e+02 }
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
                  - { var:7, quality:5.9414276123046875e+02,
                      le:4.6385577392578125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.1538633728027344e+02,
                      le:2.6144650268554688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.9525999450683594e+02,
                      le:3.6801904296875000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.7663520812988281e+01,
                      le:8.8527441024780273e-01 }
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
                  - { var:7, quality:3.9237529754638672e+01,
                      le:4.1249685668945312e+02 }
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
                  - { var:6, quality:4.3546612548828125e+02,
                      le:4.9492892456054688e+02 }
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
                  - { var:6, quality:2.8905993652343750e+02,
                      le:5.3525158691406250e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0588269042968750e+02,
                      le:2.3998840332031250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5289274597167969e+02,
                      le:3.7804284667968750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.9492164611816406e+01,
                      le:9.6201403808593750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.4588264465332031e+01,
                      le:3.9642095947265625e+02 }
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
               splits:
                  - { var:3, quality:2.1287335205078125e+02,
                      le:7.5658196210861206e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.1810062408447266e+01,
                      le:7.7632063627243042e-01 }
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
                  - { var:4, quality:1.4680145263671875e+02,
                      le:1.9983546733856201e+00 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.4009942626953125e+02,
                      le:8.1085998535156250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:8.0903778076171875e+01,
                      le:6.2169946289062500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.2061967849731445e+01,
                      le:4.0902380371093750e+02 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4649290771484375e+03,
                      le:1.4791250610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0450048828125000e+03,
                      le:1.7218927001953125e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5569104003906250e+02,
                      le:1.6014328002929688e+02 }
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
                  - { var:5, quality:8.2235260009765625e+02,
                      le:7.2093750000000000e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.9430957031250000e+02,
                      le:4.9428126215934753e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.2703942871093750e+02,
                      le:4.1666876220703125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.2235150146484375e+02,
                      le:1.6364578008651733e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.4446371459960938e+02,
                      le:1.7306536865234375e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.7302565002441406e+02,
                      le:2.8665417480468750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.7661871337890625e+02,
                      le:3.8138409423828125e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5681814575195312e+02,
                      le:2.1172547340393066e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.5423789978027344e+01,
                      le:2.1817308044433594e+02 }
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
               splits:
                  - { var:9, quality:1.5098005676269531e+02,
                      le:1.7022096252441406e+02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.3219857788085938e+02,
                      le:6.3737890625000000e+02 }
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
                  - { var:6, quality:2.1568017578125000e+02,
                      le:4.6238226318359375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8964137268066406e+02,
                      le:2.9890246582031250e+02 }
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
                  - { var:0, quality:8.4259574890136719e+01,
                      le:5.8414410400390625e+02 }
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
                  - { var:4, quality:1.6784385681152344e+02,
                      le:8.1785917282104492e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1840776062011719e+02,
                      le:4.7083499145507812e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7289744567871094e+02,
                      le:3.7328860473632812e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.2864601135253906e+01,
                      le:1.5561836242675781e+02 }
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
                  - { var:8, quality:1.4161634826660156e+02,
                      le:5.0044543457031250e+02 }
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
                  - { var:8, quality:8.8224340820312500e+02,
                      le:5.2634448242187500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.7808563232421875e+02,
                      le:2.3831597900390625e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.0098858642578125e+02,
                      le:3.3405090332031250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.0737747192382812e+02,
                      le:5.9543115234375000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.8286570739746094e+02,
                      le:4.4210211181640625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7763426208496094e+02,
                      le:3.3215359497070312e+02 }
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
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.5886105346679688e+02,
                      le:1.3070610351562500e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.3025189208984375e+02,
                      le:3.0782812500000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.5967901611328125e+02,
                      le:2.9895013427734375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.8645454406738281e+01,
                      le:1.7336490154266357e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.8023429870605469e+01,
                      le:8.8177299499511719e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0808174133300781e+01,
                      le:5.4938903808593750e+02 }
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
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.1479052734375000e+02,
                      le:5.4366625976562500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6617662429809570e+01,
                      le:3.8747061157226562e+02 }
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
                  - { var:8, quality:1.2110597991943359e+02,
                      le:5.0927896118164062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.2041608428955078e+02,
                      le:2.9159985351562500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2055426788330078e+02,
                      le:5.3476077318191528e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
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
                  - { var:2, quality:4.7450378417968750e+02,
                      le:4.1668255615234375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9014987945556641e+01,
                      le:5.7294793701171875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.0711938476562500e+03,
                      le:3.5036104917526245e-01 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.4226533508300781e+02,
                      le:3.1221322631835938e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.4789762878417969e+02,
                      le:1.3836874389648438e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.3699018859863281e+02,
                      le:5.6448339843750000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.1429321289062500e+01,
                      le:2.6298120117187500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.3931266784667969e+01,
                      le:2.9159985351562500e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1894016113281250e+03,
                      le:1.7804434204101562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.2248852539062500e+02,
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
                  - { var:4, quality:4.5767593383789062e+01,
                      le:1.2825459241867065e+00 }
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
                  - { var:8, quality:1.0500362548828125e+03,
                      le:5.7634130859375000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1129337158203125e+03,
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
                  - { var:5, quality:9.4141070556640625e+02,
                      le:2.1551875305175781e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.7403723144531250e+02,
                      le:8.7731246948242188e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.0647653198242188e+02,
                      le:4.1029968261718750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.6145828247070312e+02,
                      le:3.6879476928710938e+02 }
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
                  - { var:9, quality:1.1630065155029297e+02,
                      le:3.7941204833984375e+02 }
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
                  - { var:9, quality:3.7154147338867188e+02,
                      le:2.8484472656250000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.5926811218261719e+01,
                      le:4.1021563720703125e+02 }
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
                  - { var:6, quality:3.6108862304687500e+02,
                      le:5.9477270507812500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0947888183593750e+02,
                      le:9.8379138183593750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.0724395751953125e+02,
                      le:4.0503417968750000e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.2940859985351562e+02,
                      le:5.4374340820312500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.9476965332031250e+02,
                      le:5.3206274414062500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.2751489257812500e+02,
                      le:4.2744869995117188e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.5593664550781250e+02,
                      le:4.0101214599609375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3884547424316406e+02,
                      le:2.6714431762695312e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.0453565979003906e+02,
                      le:1.2916110839843750e+03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.5276167297363281e+02,
                      le:7.5798642635345459e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5610699462890625e+02,
                      le:2.4524374389648438e+02 }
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
                  - { var:0, quality:4.3289230346679688e+01,
                      le:7.1537634277343750e+02 }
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
                  - { var:2, quality:8.7585403442382812e+01,
                      le:4.4198339843750000e+02 }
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
               splits:
                  - { var:9, quality:2.1047262573242188e+02,
                      le:4.0704089355468750e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.5237408447265625e+02,
                      le:4.6716656494140625e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4214285888671875e+03,
                      le:2.1906875610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.1553286132812500e+03,
                      le:1.6512734985351562e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.3474194335937500e+02,
                      le:1.4487545490264893e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.3749450683593750e+02,
                      le:3.9469012451171875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.0942141723632812e+02,
                      le:3.1397784423828125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.0526283264160156e+01,
                      le:6.8419635009765625e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.5948645019531250e+02,
                      le:5.7372558593750000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.0371301269531250e+02,
                      le:4.9501367187500000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.7772058105468750e+02,
                      le:5.3195227050781250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.7851733398437500e+02,
                      le:2.0915625000000000e+02 }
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
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.8828266143798828e+01,
                      le:6.5440547466278076e-01 }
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.2878582763671875e+02,
                      le:4.5508746337890625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.8779623413085938e+02,
                      le:3.7263128662109375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.8718685913085938e+02,
                      le:5.7625280761718750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.6856555175781250e+02,
                      le:4.0280526733398438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.5681390762329102e+01,
                      le:2.5846014404296875e+02 }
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
                  - { var:7, quality:7.0204208374023438e+01,
                      le:2.8432226562500000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.5043697357177734e+01,
                      le:7.7112503051757812e+01 }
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
               splits:
                  - { var:6, quality:5.8826904296875000e+01,
                      le:4.2990075683593750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.1723789215087891e+01,
                      le:3.5154959106445312e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.7934045410156250e+02,
                      le:5.2634448242187500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.6034121704101562e+02,
                      le:2.3762892150878906e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1278530883789062e+02,
                      le:4.5214426517486572e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:8.3774810791015625e+01,
                      le:3.5149053955078125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.0975059509277344e+01,
                      le:3.9804904174804688e+02 }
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
               splits:
                  - { var:0, quality:1.7159388732910156e+02,
                      le:9.1680285644531250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2446174621582031e+02,
                      le:2.9895013427734375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3552191162109375e+02,
                      le:6.0422271728515625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1687298583984375e+02,
                      le:4.3578356933593750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.0101608276367188e+01,
                      le:4.5011834716796875e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.3775661468505859e+01,
                      le:6.2550720214843750e+02 }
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
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.4112731933593750e+01,
                      le:5.0245870971679688e+02 }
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
                  - { var:1, quality:4.2254510498046875e+02,
                      le:1.3321469726562500e+03 }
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
                  - { var:6, quality:1.2448187255859375e+03,
                      le:3.7254312133789062e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0283344726562500e+03,
                      le:3.6189617919921875e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.3432208251953125e+02,
                      le:1.6119999694824219e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.5645510864257812e+02,
                      le:1.4434317016601562e+02 }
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
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2191708984375000e+03,
                      le:2.3080624389648438e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1503184814453125e+03,
                      le:3.4956253051757812e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.1545922851562500e+02,
                      le:6.4847460937500000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.7290438842773438e+02,
                      le:5.2005395507812500e+02 }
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
               splits:
                  - { var:8, quality:6.6533638000488281e+01,
                      le:5.3953845214843750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.4525158691406250e+02,
                      le:5.1911096191406250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.7095416259765625e+02,
                      le:1.5581979751586914e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.0279565429687500e+02,
                      le:1.4308869838714600e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.6552911376953125e+02,
                      le:2.1208125305175781e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.0151458740234375e+01,
                      le:5.2163647460937500e+02 }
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
                  - { var:7, quality:4.3273662567138672e+01,
                      le:3.7483190917968750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.1723789215087891e+01,
                      le:8.0071008300781250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0659363555908203e+02,
                      le:2.0262191772460938e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.2467494964599609e+01,
                      le:1.5458850097656250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.1222745895385742e+01,
                      le:3.4246182250976562e+02 }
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
                  - { var:9, quality:9.6336410522460938e+01,
                      le:3.7263128662109375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.8327465057373047e+01,
                      le:6.9450509548187256e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.5594369888305664e+01,
                      le:6.7765856933593750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.6903121948242188e+01,
                      le:5.7372558593750000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.0244848632812500e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.7729837036132812e+02,
                      le:7.0435202121734619e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1234473419189453e+02,
                      le:2.9378125000000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.3767816543579102e+01,
                      le:2.9008752441406250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3066054344177246e+01,
                      le:2.9524060058593750e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0170099639892578e+02,
                      le:2.1244201660156250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.9484786987304688e+01,
                      le:2.0857339477539062e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:9.1682670593261719e+01,
                      le:4.6594018554687500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.8434959411621094e+01,
                      le:3.5054376220703125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.2460430145263672e+01,
                      le:4.1386114501953125e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.7910272216796875e+02,
                      le:5.2847326660156250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:6.3757480621337891e+01,
                      le:1.1693531274795532e+00 }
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
                  - { var:4, quality:4.3144641113281250e+02,
                      le:1.0316385030746460e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2215411376953125e+02,
                      le:9.6360689401626587e-01 }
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
                  - { var:6, quality:1.2152778320312500e+03,
                      le:3.9943685913085938e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1076562500000000e+03,
                      le:2.2442382812500000e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.7225122070312500e+02,
                      le:1.5887500000000000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.1635507202148438e+02,
                      le:1.1581680774688721e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.0807419586181641e+02,
                      le:1.3926089477539062e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.9640298461914062e+02,
                      le:3.3361853027343750e+02 }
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
                  - { var:9, quality:9.0863537597656250e+02,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0178128662109375e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.2171777343750000e+02,
                      le:1.0683243408203125e+03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.1682891845703125e+02,
                      le:9.1587883234024048e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.4837371826171875e+02,
                      le:2.6011248779296875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.3168194580078125e+02,
                      le:4.8700051879882812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.8657714843750000e+02,
                      le:5.7838256835937500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.5779083251953125e+01,
                      le:5.5613085937500000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.0437294006347656e+01,
                      le:3.0185937500000000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6575162887573242e+01,
                      le:3.3385894775390625e+02 }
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
                  - { var:1, quality:4.8670388793945312e+02,
                      le:4.0282189941406250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.9578030395507812e+02,
                      le:3.3713769531250000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.1810062408447266e+01,
                      le:1.2686603069305420e+00 }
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
                  - { var:2, quality:4.0219003295898438e+02,
                      le:1.7592732238769531e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:6.7033889770507812e+01,
                      le:2.9836431145668030e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.6996954345703125e+02,
                      le:4.8429412841796875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1741374206542969e+02,
                      le:6.0983703613281250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0220381164550781e+02,
                      le:4.5565100097656250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0128344726562500e+02,
                      le:5.8950244140625000e+02 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0613909912109375e+02,
                      le:3.1231250000000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.2669124603271484e+01,
                      le:8.9061560058593750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.3930053710937500e+02,
                      le:5.9178942871093750e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.4437777709960938e+02,
                      le:4.0795635986328125e+02 }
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
                  - { var:5, quality:2.1544323730468750e+02,
                      le:3.1610626220703125e+02 }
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
                  - { var:5, quality:1.4419848632812500e+03,
                      le:2.1721875000000000e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1052675781250000e+03,
                      le:4.5923840332031250e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2220321044921875e+03,
                      le:3.9469012451171875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0177588500976562e+03,
                      le:2.2238711547851562e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.4570169067382812e+02,
                      le:1.4298016357421875e+02 }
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
                  - { var:3, quality:7.1647143554687500e+02,
                      le:1.5579916536808014e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.7687580108642578e+01,
                      le:1.3271971940994263e+00 }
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
                  - { var:4, quality:7.5760260009765625e+02,
                      le:1.5581979751586914e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.1634820556640625e+02,
                      le:4.5146606445312500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.1458758544921875e+02,
                      le:5.0520483398437500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.1377716064453125e+02,
                      le:2.1289999389648438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.1679827880859375e+02,
                      le:5.1789379882812500e+02 }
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
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.7939216613769531e+01,
                      le:5.9809973144531250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.1834800720214844e+01,
                      le:4.1381436157226562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.8739788055419922e+01,
                      le:1.3471249389648438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.0393238067626953e+01,
                      le:1.6466388702392578e+00 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.4629196166992188e+01,
                      le:5.3933399915695190e-01 }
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
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.3215570068359375e+02,
                      le:4.7721844482421875e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.9141595458984375e+02,
                      le:9.7054724121093750e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.9380792236328125e+02,
                      le:2.7957501220703125e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.4979449462890625e+02,
                      le:5.0935162353515625e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.0717782592773438e+02,
                      le:2.2937962341308594e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2628054809570312e+02,
                      le:5.1619879150390625e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.8423347473144531e+01,
                      le:6.9862451171875000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.9044712066650391e+01,
                      le:6.4076000976562500e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.4364639282226562e+01,
                      le:4.3265258789062500e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.1534616088867188e+02,
                      le:3.2332266235351562e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5864639282226562e+02,
                      le:4.2761047363281250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5886595153808594e+02,
                      le:1.3713132324218750e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4800190734863281e+02,
                      le:3.5464529418945312e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.9622142791748047e+01,
                      le:3.2198895263671875e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.9302680969238281e+01,
                      le:5.3476077318191528e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5108947753906250e+01,
                      le:4.8508264160156250e+02 }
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
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5057579345703125e+03,
                      le:2.1721875000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.2283958740234375e+03,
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
                  - { var:7, quality:1.1486873779296875e+03,
                      le:4.5899169921875000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.7569024658203125e+02,
                      le:4.7407260131835938e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.8589581298828125e+02,
                      le:2.7191180419921875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.8295025634765625e+02,
                      le:2.5283981323242188e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.6466281127929688e+02,
                      le:2.9355743408203125e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.9439050292968750e+02,
                      le:1.0458542480468750e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.9846295166015625e+02,
                      le:4.4660681152343750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.6715130615234375e+02,
                      le:4.7055392456054688e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.7115063476562500e+02,
                      le:1.5902824401855469e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.5491497802734375e+02,
                      le:4.1120022583007812e+02 }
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
                  - { var:2, quality:3.2850246429443359e+01,
                      le:3.6354028320312500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.7964988708496094e+01,
                      le:1.5160259008407593e+00 }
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
                  - { var:3, quality:2.5842056274414062e+01,
                      le:6.8415600061416626e-01 }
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
                  - { var:6, quality:3.1785742187500000e+02,
                      le:4.5864611816406250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.3781762695312500e+02,
                      le:5.3692645263671875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.1788995361328125e+02,
                      le:5.1922326660156250e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.0735699462890625e+02,
                      le:2.7600622558593750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.5894445800781250e+02,
                      le:3.3280706787109375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.9304602050781250e+02,
                      le:2.8113500976562500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.7064526367187500e+02,
                      le:8.9285576343536377e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.4971794128417969e+01,
                      le:9.0572822093963623e-01 }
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
                  - { var:9, quality:1.0528492736816406e+02,
                      le:4.5154125976562500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.0470626831054688e+01,
                      le:4.0101214599609375e+02 }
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
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1737745666503906e+02,
                      le:7.5658196210861206e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4906088256835938e+02,
                      le:3.0809033203125000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3276016235351562e+02,
                      le:5.4317248535156250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3776170349121094e+02,
                      le:2.3718435668945312e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.3451229858398438e+02,
                      le:9.6906311035156250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2061967849731445e+01,
                      le:1.1833811035156250e+03 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1298979187011719e+02,
                      le:3.9839608764648438e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.9725486755371094e+01,
                      le:4.7767901611328125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2617260742187500e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.0365401611328125e+03,
                      le:8.6311203002929688e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0107220458984375e+02,
                      le:3.6057519531250000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.8319964599609375e+02,
                      le:5.7827764892578125e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2313558349609375e+03,
                      le:5.7505468750000000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1299417724609375e+03,
                      le:2.1618750000000000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.1798156738281250e+02,
                      le:4.9623803710937500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.6172979736328125e+02,
                      le:2.7191180419921875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.8109231567382812e+02,
                      le:3.4972259521484375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7019126892089844e+02,
                      le:1.8985000610351562e+02 }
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
                  - { var:3, quality:6.2521685791015625e+02,
                      le:3.1527200341224670e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.4031240844726562e+02,
                      le:1.0811250305175781e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1526732635498047e+02,
                      le:4.1784228515625000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.2738525390625000e+01,
                      le:1.7736480236053467e+00 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.3597558593750000e+02,
                      le:1.5782651901245117e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.2062854003906250e+02,
                      le:1.2686741352081299e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.2967788696289062e+02,
                      le:1.2740241289138794e+00 }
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
                  - { var:0, quality:2.4589437484741211e+01,
                      le:3.6977346801757812e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.2799293518066406e+01,
                      le:7.1690423583984375e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.8753012084960938e+02,
                      le:4.5873605346679688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.2483242797851562e+02,
                      le:1.0449987792968750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.4982994079589844e+01,
                      le:9.7810104370117188e+01 }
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
                  - { var:2, quality:3.1887799072265625e+02,
                      le:1.5730049133300781e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3041737365722656e+02,
                      le:2.6714431762695312e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.1774810791015625e+02,
                      le:2.7634884643554688e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.8814201354980469e+01,
                      le:1.4304484558105469e+02 }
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
                  - { var:7, quality:1.4712754821777344e+02,
                      le:4.1249685668945312e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.0593394470214844e+02,
                      le:8.8330972194671631e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.6575162887573242e+01,
                      le:7.4241566658020020e-01 }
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
                  - { var:3, quality:5.3348064422607422e+01,
                      le:3.8387867808341980e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.1017444610595703e+01,
                      le:9.0511149168014526e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1460791015625000e+02,
                      le:2.3896185302734375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.3639349365234375e+02,
                      le:7.0112061500549316e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9027706909179688e+02,
                      le:3.8483593750000000e+02 }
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
                  - { var:7, quality:1.0183533477783203e+02,
                      le:3.8372396850585938e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.2189483642578125e+01,
                      le:4.0299743652343750e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.3572002410888672e+01,
                      le:6.0422271728515625e+02 }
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
                  - { var:1, quality:5.7663520812988281e+01,
                      le:9.6580383300781250e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.4579437255859375e+02,
                      le:3.0016873168945312e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3736896972656250e+03,
                      le:2.1791874694824219e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.0103804931640625e+03,
                      le:4.3629980087280273e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.6222534179687500e+02,
                      le:2.1502532958984375e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7.0343951416015625e+02,
                      le:3.1242016601562500e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.3177307128906250e+02,
                      le:4.3608465576171875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.7738052368164062e+02,
                      le:3.7247778320312500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5323486328125000e+02,
                      le:3.6868130493164062e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.4022037506103516e+01,
                      le:2.8372198486328125e+02 }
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
                  - { var:9, quality:3.2332574462890625e+02,
                      le:4.1637036132812500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.7573718261718750e+02,
                      le:4.1580926513671875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.6957434082031250e+02,
                      le:1.7360434532165527e+00 }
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
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:9.9994468688964844e+01,
                      le:7.7429077148437500e+02 }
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
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.4039666748046875e+02,
                      le:3.8986514282226562e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.2822119140625000e+02,
                      le:2.1771977233886719e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.2195758819580078e+01,
                      le:1.3349426269531250e+02 }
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
                  - { var:8, quality:6.2548999023437500e+02,
                      le:5.3381945800781250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.5122668457031250e+02,
                      le:4.6497650146484375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.5095367431640625e+02,
                      le:2.1289999389648438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.4610565185546875e+02,
                      le:6.0035443305969238e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.8375990295410156e+02,
                      le:5.9469908475875854e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.7824606323242188e+02,
                      le:5.5848706054687500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.6902137756347656e+01,
                      le:1.5780055522918701e+00 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.3167010498046875e+02,
                      le:3.3418273925781250e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.6059942626953125e+02,
                      le:2.3175088500976562e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.5495016479492188e+02,
                      le:2.2901249694824219e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.5961021423339844e+01,
                      le:2.2788125610351562e+02 }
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
                  - { var:1, quality:2.9795568847656250e+02,
                      le:3.2103088378906250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6141794204711914e+01,
                      le:2.2749966430664062e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.3336099243164062e+02,
                      le:7.5715982913970947e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.3367167663574219e+02,
                      le:5.3476843261718750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9395164489746094e+02,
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
                  - { var:4, quality:1.8922990417480469e+02,
                      le:1.6980725526809692e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6118112182617188e+02,
                      le:2.4497500610351562e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.3056865692138672e+01,
                      le:3.7874468994140625e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:8.3620124816894531e+01,
                      le:3.4363360595703125e+02 }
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
                  - { var:7, quality:7.3162559509277344e+01,
                      le:5.0875338745117188e+02 }
            -
               depth: 5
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
                  - { var:1, quality:1.7315165710449219e+02,
                      le:3.8382354736328125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.7059225463867188e+02,
                      le:3.1856823730468750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.3167079162597656e+02,
                      le:2.3473437500000000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.0710502624511719e+01,
                      le:2.9159985351562500e+02 }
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
                  - { var:3, quality:5.3504680633544922e+01,
                      le:8.1216728687286377e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.4009387969970703e+01,
                      le:4.6410681152343750e+02 }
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
                  - { var:9, quality:2.5108947753906250e+01,
                      le:2.2803759765625000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5338525390625000e+03,
                      le:2.1721875000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1421613769531250e+03,
                      le:3.7254608154296875e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.7829284667968750e+02,
                      le:2.2023197937011719e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.3122509765625000e+02,
                      le:1.6021516418457031e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.7546398162841797e+01,
                      le:1.1754354095458984e+02 }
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
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0897496337890625e+03,
                      le:4.6089932250976562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.3634564208984375e+02,
                      le:4.1529913330078125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.1860528564453125e+02,
                      le:5.1448944091796875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.0834454345703125e+02,
                      le:4.7585278320312500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.2828666687011719e+02,
                      le:5.7904949951171875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0134970092773438e+02,
                      le:1.2483750152587891e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0578197479248047e+02,
                      le:4.2526168823242188e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.8180595397949219e+01,
                      le:4.9837252807617188e+02 }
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
                  - { var:0, quality:3.1940231323242188e+01,
                      le:4.4743890380859375e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1460061645507812e+02,
                      le:6.2224267578125000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.4220893859863281e+01,
                      le:4.1329974365234375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.7292385101318359e+01,
                      le:4.6238226318359375e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.7159515380859375e+02,
                      le:4.6767193603515625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.5316525268554688e+02,
                      le:7.9274993896484375e+01 }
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
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.1692938232421875e+02,
                      le:5.2665173339843750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.3923498535156250e+02,
                      le:3.6355615234375000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6615374755859375e+02,
                      le:2.5384564208984375e+02 }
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
               splits:
                  - { var:9, quality:2.4481179809570312e+02,
                      le:3.4501470947265625e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7168342590332031e+02,
                      le:2.4600625610351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.8020187377929688e+01,
                      le:3.7271588134765625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.0144512176513672e+01,
                      le:4.9694934082031250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7810171127319336e+01,
                      le:4.7921887207031250e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5951730346679688e+02,
                      le:4.0364343261718750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2565928649902344e+02,
                      le:3.9627490234375000e+02 }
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
                  - { var:0, quality:6.2844532012939453e+01,
                      le:4.5809948730468750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.0229297637939453e+01,
                      le:1.2686603069305420e+00 }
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
                  - { var:8, quality:4.8282707214355469e+01,
                      le:4.5230746459960938e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.1303771209716797e+02,
                      le:1.5407285690307617e+00 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:8.6017562866210938e+01,
                      le:7.5083088874816895e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.3505577087402344e+01,
                      le:4.8504980468750000e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.8039828491210938e+02,
                      le:3.4365921020507812e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.8846124649047852e+01,
                      le:3.9485638427734375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6484876632690430e+01,
                      le:4.2199078369140625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.3402229309082031e+01,
                      le:6.2993186712265015e-01 }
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
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2500664062500000e+03,
                      le:5.7243890380859375e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9.6088183593750000e+02,
                      le:1.6405026245117188e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.1115817260742188e+02,
                      le:4.3568310546875000e+02 }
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
               splits:
                  - { var:7, quality:1.2121811523437500e+03,
                      le:1.7565258789062500e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.6382046508789062e+02,
                      le:3.3147802734375000e+02 }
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
               splits:
                  - { var:6, quality:1.2404279785156250e+03,
                      le:3.9066778564453125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.8380236816406250e+02,
                      le:3.7643041992187500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.4788031005859375e+02,
                      le:1.4087500000000000e+02 }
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
                  - { var:0, quality:6.8240521240234375e+02,
                      le:9.1771240234375000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.7343347167968750e+02,
                      le:2.3080624389648438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.0393646240234375e+02,
                      le:4.1989025878906250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.4512866210937500e+02,
                      le:1.2686741352081299e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1082278442382812e+02,
                      le:4.1032745361328125e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0365534973144531e+02,
                      le:1.5549738407135010e+00 }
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
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.0991946411132812e+02,
                      le:5.3830316162109375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.2417217254638672e+01,
                      le:4.2996926879882812e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.5799295043945312e+02,
                      le:5.3148632812500000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.6367941284179688e+02,
                      le:3.7806845092773438e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.8548088073730469e+01,
                      le:2.6011248779296875e+02 }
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
               splits:
                  - { var:0, quality:1.2565928649902344e+02,
                      le:1.9195887756347656e+02 }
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
                  - { var:2, quality:1.7275822448730469e+02,
                      le:3.3666262817382812e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6191444396972656e+02,
                      le:5.7672058105468750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.2795074462890625e+01,
                      le:4.3941979980468750e+02 }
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
                  - { var:3, quality:1.5681877136230469e+02,
                      le:5.7779896259307861e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.4176245117187500e+02,
                      le:2.9926248168945312e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.4287451171875000e+03,
                      le:2.1635000610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1823680419921875e+03,
                      le:3.9469012451171875e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.2312976074218750e+02,
                      le:3.0608843994140625e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.8688977050781250e+02,
                      le:3.9624786376953125e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.7064630126953125e+02,
                      le:2.1949964904785156e+02 }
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
               splits:
                  - { var:9, quality:1.7866783142089844e+02,
                      le:1.4759031677246094e+02 }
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
                  - { var:7, quality:3.9116552734375000e+02,
                      le:2.7945141601562500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.7461779785156250e+02,
                      le:3.3758985996246338e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.0159689331054688e+02,
                      le:5.2307098388671875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.7129463195800781e+02,
                      le:1.5938125610351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3969491577148438e+02,
                      le:9.9443748474121094e+01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.3024360656738281e+01,
                      le:3.7393505859375000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.3447578430175781e+01,
                      le:4.2397454833984375e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.7977862548828125e+02,
                      le:4.1213433837890625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.0830532836914062e+02,
                      le:3.3299218750000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.5883816528320312e+02,
                      le:1.5837941169738770e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.3440011596679688e+02,
                      le:7.3819828033447266e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.9337745666503906e+01,
                      le:4.1665097045898438e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.4980941772460938e+01,
                      le:4.7601531982421875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1222745895385742e+01,
                      le:3.8556018066406250e+02 }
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
                  - { var:6, quality:1.5409271240234375e+02,
                      le:5.8544274902343750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.1415328979492188e+01,
                      le:6.2404052734375000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.8734179687500000e+02,
                      le:2.3268870544433594e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.3233587646484375e+02,
                      le:3.3713769531250000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.4024520874023438e+02,
                      le:4.3307641601562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.1668841552734375e+02,
                      le:2.9879968261718750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.1808222961425781e+02,
                      le:3.3326300048828125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.4052813720703125e+02,
                      le:4.3022357177734375e+02 }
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
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.5363345336914062e+02,
                      le:4.6400909423828125e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1085321044921875e+02,
                      le:3.8516891479492188e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.8448959350585938e+01,
                      le:3.4860064697265625e+02 }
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
               splits:
                  - { var:8, quality:2.1462805175781250e+02,
                      le:4.9207421875000000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.6080273437500000e+02,
                      le:1.3260864257812500e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.5590148925781250e+01,
                      le:4.7488211059570312e+02 }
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
                  - { var:6, quality:1.5273846435546875e+02,
                      le:4.3685644531250000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.2233364257812500e+03,
                      le:1.8013073730468750e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.7072045898437500e+02,
                      le:3.2906359863281250e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.6773297119140625e+02,
                      le:1.1384999847412109e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.2738525390625000e+01,
                      le:3.4279840087890625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2465130615234375e+03,
                      le:2.1725698852539062e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.2092241210937500e+03,
                      le:2.1721875000000000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.5490069580078125e+02,
                      le:5.7633972167968750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.8804754638671875e+02,
                      le:8.7456253051757812e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.1072018432617188e+02,
                      le:4.2981649780273438e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.4319616699218750e+02,
                      le:3.7830645751953125e+02 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.7706280517578125e+02,
                      le:4.7638134765625000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.2836703491210938e+02,
                      le:4.6230050659179688e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.1888787841796875e+02,
                      le:4.2237115478515625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.6218829345703125e+02,
                      le:3.4560986328125000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.6074703979492188e+02,
                      le:2.0439408874511719e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0230412292480469e+02,
                      le:7.3915942382812500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.5698825836181641e+01,
                      le:7.6486682891845703e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.5846271514892578e+01,
                      le:1.0629514160156250e+03 }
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
                  - { var:2, quality:7.8837390136718750e+02,
                      le:2.6401782226562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:6.1899420166015625e+02,
                      le:1.1920179748535156e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.4018692016601562e+02,
                      le:2.8677499389648438e+02 }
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
                  - { var:8, quality:3.0835586547851562e+02,
                      le:4.0146768188476562e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.0639695739746094e+02,
                      le:2.8228143310546875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.0135054016113281e+02,
                      le:3.7431784057617188e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.8652751922607422e+01,
                      le:3.7869219970703125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.9906172180175781e+02,
                      le:5.3001745605468750e+02 }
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
                  - { var:6, quality:2.3193995666503906e+02,
                      le:5.3462023925781250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.9578201293945312e+02,
                      le:7.5715982913970947e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.4377182006835938e+02,
                      le:4.2042956542968750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.4693818664550781e+02,
                      le:4.1186926269531250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.1586429595947266e+01,
                      le:2.8897344970703125e+02 }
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
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.9269439697265625e+01,
                      le:1.3260864257812500e+03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.7924919128417969e+01,
                      le:3.3103747558593750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3738900756835938e+02,
                      le:4.2546234130859375e+02 }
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
                  - { var:5, quality:1.5752871093750000e+03,
                      le:1.6480624389648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.0197509765625000e+03,
                      le:4.3509215116500854e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.6703613281250000e+02,
                      le:1.6180810546875000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.7642742919921875e+02,
                      le:4.5103436279296875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.6118746948242188e+02,
                      le:3.6868130493164062e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0019770812988281e+02,
                      le:2.2846403503417969e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3015902709960938e+02,
                      le:1.7021051025390625e+02 }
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
                  - { var:4, quality:2.1145657348632812e+02,
                      le:1.7360434532165527e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.0407028198242188e+02,
                      le:4.1646081542968750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.9801948547363281e+02,
                      le:8.1937921047210693e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.9646200180053711e+01,
                      le:5.0502127075195312e+02 }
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
                  - { var:7, quality:1.8740872192382812e+02,
                      le:4.0614050292968750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5634044647216797e+01,
                      le:4.7913610839843750e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.3402229309082031e+01,
                      le:3.8848431396484375e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.0956240844726562e+02,
                      le:5.3858758544921875e+02 }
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
                  - { var:6, quality:6.2771026611328125e+02,
                      le:3.7996630859375000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5018647766113281e+02,
                      le:2.1771977233886719e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.1933376312255859e+01,
                      le:1.3606419372558594e+02 }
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
                  - { var:5, quality:4.9389517211914062e+02,
                      le:2.8518749237060547e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.5224746704101562e+01,
                      le:2.9465667724609375e+02 }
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
               splits:
                  - { var:8, quality:4.7721426391601562e+02,
                      le:5.2377276611328125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.6846057128906250e+02,
                      le:4.2407055664062500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.7175331115722656e+01,
                      le:6.0250787353515625e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.9010505676269531e+01,
                      le:5.7006248474121094e+01 }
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
                  - { var:9, quality:9.0497393798828125e+02,
                      le:3.4159619140625000e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.2412362670898438e+02,
                      le:4.1186926269531250e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.8962234497070312e+02,
                      le:2.2937962341308594e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.7745794677734375e+02,
                      le:4.1394705200195312e+02 }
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
                  - { var:5, quality:1.7108078002929688e+02,
                      le:2.5900625610351562e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5888694763183594e+02,
                      le:3.4996691894531250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.6722404479980469e+01,
                      le:1.8519375610351562e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.4234945678710938e+02,
                      le:1.5209393501281738e+00 }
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
                  - { var:8, quality:7.3746078491210938e+01,
                      le:3.9954684448242188e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:6.8637249755859375e+02,
                      le:3.0725622558593750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.1096319580078125e+02,
                      le:4.6121545410156250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4096237182617188e+02,
                      le:3.6469647216796875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3522257995605469e+02,
                      le:2.6724578857421875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2062943267822266e+02,
                      le:4.3227014160156250e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.1599847412109375e+02,
                      le:8.9779394531250000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.8625930786132812e+01,
                      le:1.1494774169921875e+03 }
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
                  - { var:6, quality:1.4502900695800781e+02,
                      le:5.7528454589843750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:7.1546752929687500e+01,
                      le:9.1771240234375000e+02 }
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
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4944984130859375e+03,
                      le:2.0695623779296875e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1676323242187500e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1914042968750000e+03,
                      le:1.4407795715332031e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2084498291015625e+03,
                      le:3.9392721557617188e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.7545477294921875e+02,
                      le:2.1131007385253906e+02 }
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
               splits:
                  - { var:3, quality:7.2453710937500000e+02,
                      le:2.9270317405462265e-02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.1859631347656250e+02,
                      le:5.0520483398437500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.4065979003906250e+02,
                      le:1.5782651901245117e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.1552227783203125e+02,
                      le:4.2335705566406250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.1773349761962891e+01,
                      le:2.3953841626644135e-01 }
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
               splits:
                  - { var:8, quality:4.2835182189941406e+01,
                      le:2.3388067626953125e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.0411575317382812e+01,
                      le:1.7129347324371338e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.3492454528808594e+01,
                      le:2.0867955017089844e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.6241203308105469e+01,
                      le:3.6256567382812500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.3502355957031250e+02,
                      le:3.3326245117187500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.3964425659179688e+02,
                      le:4.2137966918945312e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4005178833007812e+02,
                      le:2.6748168945312500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.5666095733642578e+01,
                      le:2.8971972656250000e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.4022509765625000e+02,
                      le:5.4202526855468750e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.3526394653320312e+02,
                      le:3.1650000000000000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.4625000000000000e+01,
                      le:5.2528417968750000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.6012886047363281e+01,
                      le:4.7230255126953125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3476943969726562e+02,
                      le:5.7844067382812500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:8.1791732788085938e+01,
                      le:7.5658196210861206e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.3517604827880859e+01,
                      le:1.1950070800781250e+03 }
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
                  - { var:6, quality:4.4431301116943359e+01,
                      le:4.3083978271484375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:4.4009387969970703e+01,
                      le:8.7117910385131836e-01 }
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
      -
         nodes:
            -
               depth: 0
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4854888916015625e+03,
                      le:2.1635000610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1662138671875000e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.6697509765625000e+02,
                      le:2.3893188476562500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.7214196777343750e+02,
                      le:2.7287841796875000e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.1903915405273438e+02,
                      le:1.2355128479003906e+02 }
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
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1538337402343750e+03,
                      le:3.4537498474121094e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.8531558227539062e+02,
                      le:4.7048767089843750e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.7167681884765625e+02,
                      le:3.6047595214843750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.5486645507812500e+02,
                      le:4.1393170166015625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.9689526367187500e+02,
                      le:1.1587437744140625e+03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.8672302246093750e+02,
                      le:2.6001162719726562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.5351232910156250e+02,
                      le:4.0985015869140625e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.1773349761962891e+01,
                      le:6.9256967306137085e-01 }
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
                  - { var:0, quality:2.5382250976562500e+02,
                      le:5.2769750976562500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.4806208801269531e+02,
                      le:1.6663166284561157e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.3188526916503906e+02,
                      le:3.9673040771484375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.4163612365722656e+01,
                      le:2.9472384643554688e+02 }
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
                  - { var:2, quality:3.4774986267089844e+01,
                      le:3.6354028320312500e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.5339382934570312e+02,
                      le:3.5021362304687500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4523016357421875e+02,
                      le:5.2277392578125000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.6676200866699219e+01,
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
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:7.7722180175781250e+02,
                      le:5.1886450195312500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.6956433105468750e+02,
                      le:2.0335603332519531e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.0369094848632812e+02,
                      le:2.6756683349609375e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.0692842102050781e+02,
                      le:3.9987081909179688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.4857044219970703e+01,
                      le:5.1870867919921875e+02 }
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
               splits:
                  - { var:1, quality:2.7208770751953125e+02,
                      le:1.3070610351562500e+03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2443113708496094e+02,
                      le:3.8857739257812500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.5757232666015625e+01,
                      le:6.0266296386718750e+02 }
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
                  - { var:5, quality:2.0742616271972656e+02,
                      le:2.3489999389648438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.5716102600097656e+01,
                      le:6.1138737201690674e-01 }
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
                  - { var:1, quality:2.0154899597167969e+02,
                      le:3.2428033447265625e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0792773437500000e+02,
                      le:6.3658892822265625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1536863708496094e+02,
                      le:3.2748748779296875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.5842056274414062e+01,
                      le:3.5054376220703125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.6925787353515625e+02,
                      le:6.8312512207031250e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.2795074462890625e+01,
                      le:4.7503231811523438e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4354151611328125e+03,
                      le:2.1973750305175781e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1714207763671875e+03,
                      le:3.7173352050781250e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0978154296875000e+03,
                      le:2.1681134033203125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.3089422607421875e+02,
                      le:3.3175457763671875e+02 }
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
                  - { var:6, quality:7.6894323730468750e+02,
                      le:5.2931799316406250e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.5784902954101562e+02,
                      le:4.0100802612304688e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.4764468383789062e+02,
                      le:9.9600329589843750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.3671862792968750e+02,
                      le:2.1165625000000000e+02 }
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
                  - { var:5, quality:2.9516029357910156e+01,
                      le:1.4623124694824219e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.7778570556640625e+02,
                      le:5.7488635253906250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.5083154296875000e+02,
                      le:4.3335562133789062e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.1814098358154297e+02,
                      le:4.9270568847656250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.1720354461669922e+02,
                      le:2.0820352172851562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.5973369598388672e+01,
                      le:1.2390861511230469e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.9398513793945312e+01,
                      le:6.8006677246093750e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.7576046752929688e+02,
                      le:1.4568376541137695e+00 }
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
                  - { var:0, quality:6.9420916748046875e+02,
                      le:4.6629956054687500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.5454895019531250e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.4744006347656250e+02,
                      le:2.4690718078613281e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.0027793884277344e+01,
                      le:7.1910059452056885e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8175765991210938e+01,
                      le:3.6650158691406250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.1267105102539062e+02,
                      le:4.5778775024414062e+02 }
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
               splits:
                  - { var:1, quality:2.2085821533203125e+02,
                      le:1.2961162109375000e+03 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.4780364990234375e+02,
                      le:2.4339373779296875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.7289989471435547e+01,
                      le:2.9796136474609375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.9414133071899414e+01,
                      le:5.4834020996093750e+02 }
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
                  - { var:5, quality:3.5981571197509766e+01,
                      le:2.3159375000000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.1802385330200195e+01,
                      le:4.8299227905273438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.4162728881835938e+02,
                      le:5.7835711669921875e+02 }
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
                  - { var:6, quality:1.2299166107177734e+02,
                      le:4.8989257812500000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.1947898864746094e+01,
                      le:4.2874530029296875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.1716211318969727e+01,
                      le:1.3949638671875000e+03 }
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
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2404333496093750e+03,
                      le:3.6882098388671875e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.3047918701171875e+02,
                      le:2.9975744628906250e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.0171578979492188e+02,
                      le:4.2030823230743408e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.4120217895507812e+02,
                      le:1.8168750762939453e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.5427879333496094e+01,
                      le:1.7914749145507812e+02 }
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
                  - { var:9, quality:5.3152136230468750e+02,
                      le:1.6999368286132812e+02 }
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
                  - { var:8, quality:1.7866783142089844e+02,
                      le:3.1253833007812500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.9388565063476562e+02,
                      le:3.8122906494140625e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.1379443359375000e+02,
                      le:8.3706115722656250e+01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.5941815185546875e+02,
                      le:1.5339903831481934e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.4185253906250000e+02,
                      le:4.1393170166015625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.5626538085937500e+02,
                      le:8.5237240791320801e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.0554858398437500e+02,
                      le:2.7299731969833374e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.4437103271484375e+02,
                      le:4.7398449707031250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.5915124511718750e+02,
                      le:1.1487144775390625e+03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.3996813964843750e+02,
                      le:8.0619108676910400e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.5553436279296875e+01,
                      le:4.0567846679687500e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.2960510253906250e+01,
                      le:1.0185347900390625e+03 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.9895336151123047e+01,
                      le:2.5547499084472656e+02 }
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
                  - { var:7, quality:2.6623083496093750e+02,
                      le:4.8659484863281250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.6488858032226562e+02,
                      le:4.7281250000000000e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.2655807495117188e+02,
                      le:5.3747692871093750e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0761700439453125e+02,
                      le:1.8525000000000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.0161346435546875e+01,
                      le:5.1715692138671875e+02 }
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
                  - { var:0, quality:8.3760299682617188e+01,
                      le:3.6577392578125000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.1647605895996094e+01,
                      le:1.3177335205078125e+03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.8155799865722656e+01,
                      le:4.3602859497070312e+02 }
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
                  - { var:2, quality:2.6575162887573242e+01,
                      le:3.8020126342773438e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8361042785644531e+02,
                      le:5.2848449707031250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5348535156250000e+02,
                      le:1.3386874389648438e+02 }
            -
               depth: 7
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
                  - { var:3, quality:2.4475248718261719e+02,
                      le:4.5482999086380005e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.0678808593750000e+02,
                      le:4.3594750976562500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5332472229003906e+02,
                      le:5.3869409179687500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.0627655029296875e+01,
                      le:5.8762496948242188e+01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.4597953796386719e+01,
                      le:3.5523635864257812e+02 }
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
                  - { var:8, quality:1.0167291259765625e+02,
                      le:2.1818115234375000e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:9.4684677124023438e+01,
                      le:2.6535229492187500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0963745117187500e+02,
                      le:1.6024374389648438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1934676361083984e+02,
                      le:5.3056494140625000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.6705333709716797e+01,
                      le:1.5845086574554443e+00 }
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
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3740839843750000e+03,
                      le:2.1564999389648438e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.1232612304687500e+03,
                      le:1.7037969970703125e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.4594305419921875e+02,
                      le:4.8719448852539062e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.6694786071777344e+02,
                      le:1.3964788818359375e+02 }
            -
               depth: 4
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
                  - { var:6, quality:1.2438267822265625e+03,
                      le:3.9513540649414062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.5412554931640625e+02,
                      le:2.2137820434570312e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.1491455078125000e+01,
                      le:1.0778984069824219e+02 }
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
                  - { var:8, quality:1.1965958251953125e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.8464141845703125e+02,
                      le:4.2543170166015625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.2634832763671875e+02,
                      le:5.1789379882812500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.1831677246093750e+02,
                      le:3.4744628906250000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.4764710998535156e+02,
                      le:5.6125183105468750e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.1298416137695312e+01,
                      le:4.9975281953811646e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.4668872833251953e+01,
                      le:5.7372137451171875e+02 }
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
               depth: 8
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
                  - { var:8, quality:1.3813774108886719e+02,
                      le:3.5297915649414062e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.7532220458984375e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.2239862060546875e+02,
                      le:2.7206250000000000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.7335586547851562e+02,
                      le:2.3996913146972656e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.0447167968750000e+02,
                      le:7.0060516357421875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.3455894470214844e+01,
                      le:2.4895001220703125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.9337745666503906e+01,
                      le:2.6408453369140625e+02 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4501486206054688e+02,
                      le:3.8088156127929688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.0541638183593750e+02,
                      le:1.3008835449218750e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.5463939666748047e+01,
                      le:3.4279998779296875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.6575162887573242e+01,
                      le:4.0114904785156250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.6817681884765625e+02,
                      le:4.3271597290039062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.4259292602539062e+02,
                      le:4.5299822998046875e+02 }
            -
               depth: 4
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
                  - { var:8, quality:1.2592001953125000e+03,
                      le:1.7592034912109375e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3613308105468750e+03,
                      le:1.0042500305175781e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.1576391601562500e+02,
                      le:2.1681134033203125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.5009741210937500e+02,
                      le:4.4932565307617188e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.6614901733398438e+02,
                      le:4.0825323486328125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.9444152832031250e+02,
                      le:7.3697626590728760e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.7624896240234375e+02,
                      le:3.6034576416015625e+02 }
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
                  - { var:4, quality:3.4987213134765625e+01,
                      le:6.7068982124328613e-01 }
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
                  - { var:9, quality:1.4225303649902344e+02,
                      le:3.7542980957031250e+02 }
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
                  - { var:6, quality:5.6001190185546875e+02,
                      le:6.2326611328125000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.9239721679687500e+02,
                      le:4.4224938964843750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.3286999511718750e+02,
                      le:4.6052612304687500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.0311318969726562e+02,
                      le:4.2671697998046875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.2486543273925781e+02,
                      le:4.8951242065429688e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.0932945251464844e+02,
                      le:2.1401875305175781e+02 }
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
                  - { var:0, quality:3.5288720703125000e+02,
                      le:9.5217285156250000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5597552490234375e+02,
                      le:2.4289373779296875e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5019216918945312e+02,
                      le:2.5812036132812500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.2065249633789062e+02,
                      le:1.7336490154266357e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0690780639648438e+02,
                      le:2.4058560180664062e+02 }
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
                  - { var:8, quality:2.8331432342529297e+01,
                      le:2.3214700317382812e+02 }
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
                  - { var:9, quality:2.3747782897949219e+02,
                      le:3.2082678222656250e+02 }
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
                  - { var:2, quality:5.1447674560546875e+02,
                      le:2.6938653564453125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.0878439331054688e+02,
                      le:1.5936044311523438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.1709210205078125e+02,
                      le:3.2940509033203125e+02 }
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
                  - { var:0, quality:1.1853939819335938e+02,
                      le:3.4750241088867188e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1228006744384766e+02,
                      le:3.3917901611328125e+02 }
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
                  - { var:5, quality:1.4502195739746094e+02,
                      le:3.0328125000000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:9.4732238769531250e+01,
                      le:1.0406939697265625e+03 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0175506591796875e+02,
                      le:1.8887500000000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.8625930786132812e+01,
                      le:5.3488024902343750e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9.3979545593261719e+01,
                      le:9.1771240234375000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.9828636169433594e+01,
                      le:5.1929376220703125e+02 }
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
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4715039062500000e+03,
                      le:2.1906875610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1376210937500000e+03,
                      le:5.7505468750000000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.7134143066406250e+02,
                      le:4.2047843337059021e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.1706268310546875e+02,
                      le:1.4362799072265625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.8618859863281250e+02,
                      le:2.3646557617187500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.6671038818359375e+02,
                      le:4.2683685302734375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.1051800537109375e+02,
                      le:3.5094030761718750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.3252331542968750e+02,
                      le:3.2656890869140625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.4838574218750000e+02,
                      le:1.6560624694824219e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.4218183898925781e+02,
                      le:4.6656301879882812e+02 }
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
               splits:
                  - { var:6, quality:2.7210592269897461e+01,
                      le:4.6197381591796875e+02 }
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
                  - { var:6, quality:1.0705359649658203e+02,
                      le:4.7839797973632812e+02 }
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
                  - { var:5, quality:7.9513259887695312e+01,
                      le:1.4216874694824219e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.2829138183593750e+02,
                      le:3.8986514282226562e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.3296621704101562e+02,
                      le:2.0871820068359375e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.7287040710449219e+01,
                      le:1.3606419372558594e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.0711550903320312e+02,
                      le:1.7541647338867188e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.2535821533203125e+02,
                      le:1.3248796386718750e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.1449133300781250e+02,
                      le:5.2298510742187500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.5907043457031250e+02,
                      le:3.5595944213867188e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.5634044647216797e+01,
                      le:7.1393753051757812e+01 }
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
                  - { var:1, quality:1.8091149902343750e+02,
                      le:5.7597436523437500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.2799293518066406e+01,
                      le:3.6305859375000000e+02 }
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
                  - { var:2, quality:1.7071147155761719e+02,
                      le:2.7024047851562500e+02 }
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
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.5693896484375000e+02,
                      le:5.2212500000000000e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.4411334228515625e+02,
                      le:2.6413125610351562e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.0638925170898438e+02,
                      le:2.3996913146972656e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.7574275970458984e+01,
                      le:3.7290481567382812e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3081806945800781e+02,
                      le:9.1680285644531250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.3019641113281250e+02,
                      le:4.0351528930664062e+02 }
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
                  - { var:5, quality:4.7056365966796875e+01,
                      le:3.0290625000000000e+02 }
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
                  - { var:0, quality:4.8156820678710938e+02,
                      le:6.6821740722656250e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.4865127563476562e+02,
                      le:4.5652572631835938e+02 }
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
                  - { var:8, quality:5.6197307586669922e+01,
                      le:4.2000262451171875e+02 }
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
                  - { var:7, quality:1.2923320312500000e+03,
                      le:1.6814187622070312e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.4123339843750000e+02,
                      le:1.2557328796386719e+02 }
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
                  - { var:6, quality:1.3069368896484375e+03,
                      le:3.7196380615234375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:8.4101501464843750e+02,
                      le:2.2368215942382812e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.7725640869140625e+02,
                      le:2.6320193481445312e+02 }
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
                  - { var:7, quality:1.2409765625000000e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.8858166503906250e+02,
                      le:4.0433502197265625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1373068237304688e+02,
                      le:1.6796705627441406e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.5086341857910156e+01,
                      le:4.1656423950195312e+02 }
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
                  - { var:5, quality:7.8302917480468750e+02,
                      le:2.5900625610351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.7344952392578125e+02,
                      le:1.5153154134750366e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.3642462158203125e+02,
                      le:2.0641874694824219e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.7731895446777344e+01,
                      le:5.2546972656250000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.8140502929687500e+01,
                      le:2.2317431640625000e+02 }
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
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.2521224975585938e+01,
                      le:3.7977938842773438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.3268638610839844e+01,
                      le:4.8568255615234375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.4896720886230469e+01,
                      le:7.4572839355468750e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.8763084411621094e+01,
                      le:4.4313922524452209e-01 }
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
                  - { var:0, quality:6.1412725830078125e+02,
                      le:2.3748138427734375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.1391793823242188e+02,
                      le:3.2940509033203125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.0800811767578125e+02,
                      le:1.0330926513671875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.0831970214843750e+01,
                      le:1.3035624694824219e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.8450189208984375e+02,
                      le:4.9913671875000000e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.8741540527343750e+02,
                      le:5.3275001525878906e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.9065802001953125e+02,
                      le:5.1656085205078125e+02 }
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
               splits:
                  - { var:6, quality:1.3439350891113281e+02,
                      le:5.3001745605468750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.4982994079589844e+01,
                      le:3.3505050659179688e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9170257568359375e+02,
                      le:1.4836250305175781e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.5296136474609375e+02,
                      le:3.0389373779296875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.5953558349609375e+02,
                      le:5.7870617675781250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.5215199279785156e+02,
                      le:1.1711813964843750e+03 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.0710502624511719e+01,
                      le:5.2256072998046875e+02 }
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
                  - { var:3, quality:1.5661891174316406e+02,
                      le:7.5658196210861206e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.1982208251953125e+01,
                      le:9.0589207410812378e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.4731090545654297e+01,
                      le:3.9993646240234375e+02 }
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
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3091149902343750e+03,
                      le:1.2413080596923828e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2889351806640625e+03,
                      le:3.9641653442382812e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:6.4727142333984375e+02,
                      le:2.4310336112976074e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.6675299072265625e+02,
                      le:7.9187238216400146e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.5987890625000000e+02,
                      le:3.4400616455078125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1344480895996094e+02,
                      le:1.8260815429687500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.0769464111328125e+02,
                      le:2.2620001220703125e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.0956447601318359e+01,
                      le:8.9581253051757812e+01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.5204456329345703e+01,
                      le:2.2609411621093750e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4668872833251953e+01,
                      le:2.2769334411621094e+02 }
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
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1649000244140625e+03,
                      le:2.3080624389648438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.2149648437500000e+03,
                      le:5.6547412109375000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.4408416748046875e+02,
                      le:9.3532019042968750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.1647955322265625e+02,
                      le:1.5435000610351562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.7522943115234375e+02,
                      le:1.6842583417892456e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.7210592269897461e+01,
                      le:3.1721948242187500e+02 }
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
                  - { var:9, quality:3.6592022705078125e+02,
                      le:3.5941809082031250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.8144729614257812e+01,
                      le:4.1609289550781250e+02 }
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
                  - { var:2, quality:7.2686195373535156e+01,
                      le:5.4117443847656250e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.4525219726562500e+02,
                      le:2.9663751220703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.5774584960937500e+02,
                      le:5.1877343750000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.4564102172851562e+01,
                      le:3.0449963378906250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.5276027679443359e+01,
                      le:8.2270214843750000e+02 }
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
                  - { var:4, quality:4.6323257446289062e+01,
                      le:8.3790493011474609e-01 }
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
                  - { var:2, quality:4.2065313720703125e+02,
                      le:3.2061291503906250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.4009387969970703e+01,
                      le:3.7632806396484375e+02 }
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
                  - { var:7, quality:1.5521374511718750e+02,
                      le:5.4988000488281250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3268997192382812e+02,
                      le:4.3884484863281250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1793755340576172e+02,
                      le:1.3713132324218750e+03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.2669124603271484e+01,
                      le:4.3083978271484375e+02 }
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
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3454560546875000e+03,
                      le:1.1941401672363281e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3527709960937500e+03,
                      le:2.1618750000000000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1641149902343750e+03,
                      le:5.7505297851562500e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.2817980957031250e+02,
                      le:2.8513905405998230e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7382559204101562e+02,
                      le:3.2595373535156250e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.3772242736816406e+02,
                      le:1.6214833259582520e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.7663520812988281e+01,
                      le:3.8818075561523438e+02 }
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
               splits:
                  - { var:9, quality:2.2673832702636719e+02,
                      le:3.5072711181640625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2537039184570312e+02,
                      le:4.6760162353515625e+02 }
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
                  - { var:1, quality:3.1728006362915039e+01,
                      le:3.4626312255859375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.2148199462890625e+02,
                      le:3.7085180664062500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.8160742187500000e+02,
                      le:1.3407144775390625e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.5145239257812500e+02,
                      le:4.0823468017578125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4563305664062500e+02,
                      le:6.0568609619140625e+02 }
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
                  - { var:2, quality:3.3180886840820312e+02,
                      le:2.8238476562500000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1171358489990234e+02,
                      le:5.0283944702148438e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0989203643798828e+02,
                      le:4.2167944335937500e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.5756381225585938e+02,
                      le:3.9670346069335938e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.6053952026367188e+02,
                      le:2.0661874389648438e+02 }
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.0515924072265625e+02,
                      le:5.2425714111328125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.2629376220703125e+02,
                      le:3.7081481933593750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.6773345947265625e+02,
                      le:3.7256610107421875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.4346478271484375e+02,
                      le:2.7720544433593750e+02 }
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
                  - { var:8, quality:6.7256271362304688e+01,
                      le:3.5692504882812500e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.6856792449951172e+01,
                      le:5.1253454589843750e+02 }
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
                  - { var:0, quality:2.3213304138183594e+02,
                      le:5.8672009277343750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.3455151367187500e+02,
                      le:1.3070610351562500e+03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.7921371459960938e+01,
                      le:2.3489999389648438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.9622142791748047e+01,
                      le:6.1138737201690674e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.3431098937988281e+01,
                      le:3.2748748779296875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.4982994079589844e+01,
                      le:1.3850595703125000e+03 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.9043853759765625e+02,
                      le:4.0704089355468750e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.3885522460937500e+02,
                      le:1.4848777055740356e+00 }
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
                  - { var:9, quality:1.2862515869140625e+03,
                      le:1.1941401672363281e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.2288450927734375e+03,
                      le:4.3620385742187500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3142601318359375e+03,
                      le:2.2144999694824219e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.4115979003906250e+02,
                      le:4.2756248474121094e+01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9786619567871094e+02,
                      le:3.1653121948242188e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.3421804428100586e+01,
                      le:3.6862051391601562e+02 }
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
               splits:
                  - { var:3, quality:7.0999371337890625e+02,
                      le:1.1709196865558624e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.6027923583984375e+01,
                      le:4.2449542236328125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.6104770660400391e+01,
                      le:4.0259985351562500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.0343845367431641e+01,
                      le:1.3283312988281250e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.0515490722656250e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.7263647460937500e+02,
                      le:1.5760490894317627e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.6443804931640625e+02,
                      le:1.1667193603515625e+03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.5833862304687500e+02,
                      le:8.5550862550735474e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.9408294677734375e+02,
                      le:4.4998333740234375e+02 }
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
                  - { var:7, quality:5.7948852539062500e+02,
                      le:4.1529913330078125e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:9.2143013000488281e+01,
                      le:5.7510668945312500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.9929325103759766e+01,
                      le:1.6056973266601562e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.4881099700927734e+01,
                      le:3.4788165283203125e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.0620904541015625e+02,
                      le:4.0947418212890625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.7376544189453125e+02,
                      le:2.7996875000000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.4385577392578125e+02,
                      le:2.6806738281250000e+02 }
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
               splits:
                  - { var:9, quality:6.5022689819335938e+01,
                      le:2.6370101928710938e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.9484786987304688e+01,
                      le:6.3455277681350708e-01 }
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
                  - { var:1, quality:2.6321502685546875e+02,
                      le:1.3062801513671875e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9126516723632812e+02,
                      le:2.3533749389648438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.1438938140869141e+01,
                      le:6.6078820800781250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.0666948318481445e+01,
                      le:2.5311026000976562e+02 }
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
                  - { var:6, quality:1.9752313613891602e+01,
                      le:3.6901965332031250e+02 }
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
               splits:
                  - { var:8, quality:1.7362510681152344e+02,
                      le:2.9786993408203125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.8175765991210938e+01,
                      le:2.4289373779296875e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.2231000518798828e+02,
                      le:1.7553510665893555e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1910713195800781e+02,
                      le:5.1314282226562500e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.3467828369140625e+02,
                      le:4.8680761718750000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.6433120727539062e+02,
                      le:7.3656046390533447e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.4781311035156250e+02,
                      le:5.3858758544921875e+02 }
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
                  - { var:7, quality:5.4369186401367188e+01,
                      le:4.9561853027343750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:8.3928779602050781e+01,
                      le:2.8121249389648438e+02 }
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
                  - { var:5, quality:1.5623903808593750e+03,
                      le:2.1721875000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1291273193359375e+03,
                      le:3.7601165771484375e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.4453131103515625e+02,
                      le:2.4287913513183594e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.8986322021484375e+02,
                      le:3.0608843994140625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.7678610229492188e+02,
                      le:2.2261183166503906e+02 }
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
                  - { var:8, quality:2.5268710327148438e+02,
                      le:2.7929541015625000e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:8.2537231445312500e+02,
                      le:2.6743832230567932e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.1257012939453125e+02,
                      le:5.2336242675781250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1697953033447266e+02,
                      le:6.0246575927734375e+02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.2560211181640625e+02,
                      le:5.2335235595703125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.9448016357421875e+02,
                      le:2.1165625000000000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.0332507324218750e+02,
                      le:1.5549738407135010e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.8058414459228516e+01,
                      le:5.3963818359375000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.6518611907958984e+01,
                      le:1.6478487253189087e+00 }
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
                  - { var:5, quality:2.2507730484008789e+01,
                      le:1.4567498779296875e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.1044032287597656e+02,
                      le:4.3632128906250000e+02 }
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
                  - { var:2, quality:8.3597680664062500e+02,
                      le:2.6713073730468750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.1060076904296875e+02,
                      le:3.3713769531250000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8785676574707031e+02,
                      le:4.2467489624023438e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.4600354003906250e+02,
                      le:4.1684863281250000e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.8536056518554688e+01,
                      le:4.3478945922851562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.9788600921630859e+01,
                      le:3.9260073852539062e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.5203491210937500e+02,
                      le:3.2064477539062500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8213150024414062e+02,
                      le:5.2782751464843750e+02 }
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
                  - { var:3, quality:2.2169236755371094e+02,
                      le:5.8575963973999023e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2776092529296875e+02,
                      le:3.6776879882812500e+02 }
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
                  - { var:8, quality:1.6802732849121094e+02,
                      le:4.7767901611328125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.5812583923339844e+01,
                      le:2.7251251220703125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0355251312255859e+01,
                      le:4.9898101806640625e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.3202816772460938e+02,
                      le:4.2011074829101562e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2331972656250000e+03,
                      le:3.6901708984375000e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0108546752929688e+03,
                      le:2.0221102905273438e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.5311614990234375e+02,
                      le:3.1408605957031250e+02 }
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
                  - { var:9, quality:1.0195992431640625e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.0711860351562500e+03,
                      le:4.4099090576171875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.3842022705078125e+02,
                      le:3.2508795166015625e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.2320489501953125e+02,
                      le:2.7206762695312500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.4342346191406250e+02,
                      le:4.0115191650390625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1202907562255859e+01,
                      le:4.1045336914062500e+02 }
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
                  - { var:4, quality:4.5998001098632812e+02,
                      le:1.5782651901245117e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.6675457763671875e+02,
                      le:4.6320861816406250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.9039105224609375e+02,
                      le:9.0721946954727173e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.0073266601562500e+02,
                      le:2.9255624389648438e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.9440405273437500e+02,
                      le:3.9180569458007812e+02 }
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
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.3191604614257812e+01,
                      le:5.5547418212890625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.2551605224609375e+01,
                      le:6.9247253417968750e+02 }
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
                  - { var:9, quality:3.0355251312255859e+01,
                      le:3.6959661865234375e+02 }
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
                  - { var:9, quality:4.6067172241210938e+02,
                      le:3.3260546875000000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.4627749633789062e+02,
                      le:2.3428369140625000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.4812527465820312e+02,
                      le:5.2229052734375000e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.5147030639648438e+02,
                      le:9.7206253051757812e+01 }
            -
               depth: 7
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
                  - { var:2, quality:1.3276042175292969e+02,
                      le:4.5565100097656250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0456089019775391e+02,
                      le:3.3746459960937500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:6.5005119323730469e+01,
                      le:5.3678967285156250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8524753570556641e+01,
                      le:2.6095846557617188e+02 }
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
                  - { var:2, quality:5.7663520812988281e+01,
                      le:2.6491818237304688e+02 }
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
                  - { var:9, quality:7.0855239868164062e+01,
                      le:3.9013159179687500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.5842056274414062e+01,
                      le:3.9916223144531250e+02 }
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
                  - { var:9, quality:7.0478439331054688e+01,
                      le:4.2575262451171875e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.5359649658203125e+02,
                      le:4.9790097045898438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.0985333251953125e+02,
                      le:1.7632499694824219e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3732478027343750e+03,
                      le:2.2144999694824219e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1995754394531250e+03,
                      le:5.7236560058593750e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1629331054687500e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.2754431152343750e+02,
                      le:1.5374649763107300e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.5106805419921875e+02,
                      le:4.1818748474121094e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7020642089843750e+02,
                      le:3.1363827514648438e+02 }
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
                  - { var:6, quality:9.4706054687500000e+02,
                      le:3.7295129394531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4365228271484375e+02,
                      le:2.2765176391601562e+02 }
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
                  - { var:8, quality:7.8949230957031250e+02,
                      le:4.8799996948242188e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.5360156250000000e+02,
                      le:7.9622259521484375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.6442222595214844e+01,
                      le:8.0626928710937500e+02 }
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
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5887149047851562e+02,
                      le:3.3804754638671875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0101091766357422e+02,
                      le:2.0262191772460938e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.9148508071899414e+01,
                      le:1.8197605609893799e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.6705333709716797e+01,
                      le:1.0597522735595703e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:9.3739524841308594e+01,
                      le:2.8025378417968750e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0099455261230469e+02,
                      le:4.1759271240234375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.3700872802734375e+02,
                      le:3.3349334716796875e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.3545138549804688e+02,
                      le:2.5438751220703125e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2257514190673828e+02,
                      le:4.9134832763671875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.0911064147949219e+01,
                      le:2.2901249694824219e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.4971794128417969e+01,
                      le:3.6671301269531250e+02 }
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
                  - { var:6, quality:5.7476425170898438e+01,
                      le:4.0513287353515625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.5842056274414062e+01,
                      le:1.1527033691406250e+03 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.6518611907958984e+01,
                      le:4.3657431030273438e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9165298461914062e+02,
                      le:2.4134005737304688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6587245178222656e+02,
                      le:4.5253753662109375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.6185905456542969e+01,
                      le:3.1522650146484375e+02 }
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
                  - { var:0, quality:4.9785714721679688e+02,
                      le:5.4119915771484375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.3260882568359375e+02,
                      le:5.6569488525390625e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.2543170928955078e+01,
                      le:6.0151708984375000e+02 }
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
                  - { var:6, quality:1.2269818878173828e+02,
                      le:5.2865270996093750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.9139030456542969e+01,
                      le:1.3713132324218750e+03 }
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
                  - { var:3, quality:7.9989624023437500e+01,
                      le:8.8023841381072998e-01 }
            -
               depth: 5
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4257626953125000e+03,
                      le:1.6825000000000000e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.0910560302734375e+03,
                      le:1.4343014526367188e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.4589929199218750e+02,
                      le:4.2005383300781250e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.8631256103515625e+02,
                      le:2.2884182739257812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.6126522827148438e+02,
                      le:1.6103295898437500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.1268089294433594e+01,
                      le:5.4724536132812500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.1321545410156250e+02,
                      le:7.3037498474121094e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.9757781982421875e+02,
                      le:4.9388992309570312e+02 }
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
                  - { var:7, quality:2.9407775878906250e+02,
                      le:3.8880487060546875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.6440029907226562e+02,
                      le:6.5058831787109375e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.7583233642578125e+02,
                      le:3.0595523071289062e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.6753292846679688e+02,
                      le:4.0608264160156250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.7262133789062500e+02,
                      le:5.0970880126953125e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.9504627227783203e+01,
                      le:4.9870935058593750e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.7312966918945312e+02,
                      le:5.9785510253906250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.6643292236328125e+02,
                      le:5.3747692871093750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.3170166015625000e+01,
                      le:1.8793045043945312e+02 }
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
                  - { var:6, quality:8.4113372802734375e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.2895587158203125e+02,
                      le:2.3981176757812500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.6679580688476562e+02,
                      le:4.5649600219726562e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.0830084228515625e+02,
                      le:3.8090716552734375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.6620510101318359e+01,
                      le:3.2761566162109375e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.2291267395019531e+01,
                      le:1.2124543457031250e+03 }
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
                  - { var:1, quality:5.1746179199218750e+02,
                      le:2.0764596557617188e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.2298358154296875e+02,
                      le:4.2458047485351562e+02 }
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
                  - { var:6, quality:3.2773059082031250e+02,
                      le:5.3111523437500000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.3229370117187500e+02,
                      le:3.5135577392578125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5.4412750244140625e+01,
                      le:4.2531423950195312e+02 }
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
                  - { var:1, quality:3.1317962646484375e+02,
                      le:5.5238195800781250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.3931365966796875e+01,
                      le:3.8920831298828125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.9628507614135742e+01,
                      le:4.5613757324218750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.7236213684082031e+01,
                      le:3.6225244140625000e+02 }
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
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3875654296875000e+03,
                      le:2.2141250610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1475988769531250e+03,
                      le:5.7153625488281250e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1128833007812500e+03,
                      le:1.6180810546875000e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.9930001831054688e+02,
                      le:1.4389318847656250e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.6678228759765625e+02,
                      le:1.4326591491699219e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.9899761962890625e+02,
                      le:2.8700000762939453e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.4350265502929688e+01,
                      le:3.7924456787109375e+02 }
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
                  - { var:6, quality:8.9960186767578125e+02,
                      le:3.9065274047851562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.8840893554687500e+02,
                      le:3.1677709960937500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.6271255493164062e+01,
                      le:7.3168746948242188e+01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.9771270751953125e+02,
                      le:1.3078122138977051e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.5355444335937500e+02,
                      le:5.2729589843750000e+02 }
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
                  - { var:2, quality:6.5591720581054688e+01,
                      le:3.9105981445312500e+02 }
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
                  - { var:5, quality:3.1578018188476562e+02,
                      le:1.4567498779296875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7903625488281250e+02,
                      le:1.1288713836669922e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.7972677612304688e+02,
                      le:2.1472283935546875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7874560546875000e+02,
                      le:6.1756066894531250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.1566154479980469e+02,
                      le:3.9282769775390625e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.1043016815185547e+02,
                      le:3.1223156738281250e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:7.5816741943359375e+01,
                      le:3.9478997802734375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.2378475189208984e+01,
                      le:9.6201403808593750e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.7210592269897461e+01,
                      le:5.4971044921875000e+02 }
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
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.9249224853515625e+02,
                      le:4.2763980102539062e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.0514300537109375e+02,
                      le:2.7996875000000000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.4238003540039062e+02,
                      le:2.0372348022460938e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.4002227783203125e+02,
                      le:2.2909375000000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.2306888580322266e+01,
                      le:2.2788125610351562e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.0000757598876953e+02,
                      le:3.2035675048828125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.3450065612792969e+01,
                      le:3.1715155029296875e+02 }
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
               splits:
                  - { var:8, quality:6.6160018920898438e+01,
                      le:3.9399362182617188e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.4719688415527344e+01,
                      le:5.5251873779296875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.1586990356445312e+02,
                      le:5.3396325683593750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.2537882995605469e+02,
                      le:4.5113085937500000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.6142879486083984e+01,
                      le:3.3824072265625000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.9122100830078125e+01,
                      le:4.2217587280273438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.4896720886230469e+01,
                      le:3.5808245849609375e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1788497924804688e+02,
                      le:7.1131789684295654e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.1684112548828125e+01,
                      le:9.0589207410812378e-01 }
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
                  - { var:7, quality:1.4527073669433594e+02,
                      le:4.7598175048828125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.5464199066162109e+01,
                      le:4.3444808959960938e+02 }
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
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3324412841796875e+03,
                      le:1.2368083190917969e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.6495922851562500e+02,
                      le:8.0964192748069763e-02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7517448425292969e+02,
                      le:3.2771249389648438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6396087646484375e+02,
                      le:3.2634503173828125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.6141433715820312e+02,
                      le:2.3016297912597656e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0355251312255859e+01,
                      le:5.4542047119140625e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:2.9622142791748047e+01,
                      le:5.2509997558593750e+02 }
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
                  - { var:7, quality:1.0951297607421875e+03,
                      le:4.4290313720703125e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.3008262939453125e+03,
                      le:3.7185559082031250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.9591656494140625e+02,
                      le:3.4762951660156250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4557618713378906e+02,
                      le:2.2289398193359375e+02 }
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
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.5256433105468750e+02,
                      le:4.6131225585937500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.6125073242187500e+02,
                      le:4.4936395263671875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.3494561767578125e+02,
                      le:1.5782651901245117e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.9776464843750000e+02,
                      le:4.1120022583007812e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.2133868408203125e+02,
                      le:4.1808560180664062e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1076585388183594e+02,
                      le:3.5730474853515625e+02 }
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
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.1068946838378906e+02,
                      le:3.7212515258789062e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.0594884872436523e+01,
                      le:2.6864373779296875e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.2267333984375000e+01,
                      le:2.3214700317382812e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.1665515899658203e+01,
                      le:3.0339111328125000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.8433338165283203e+01,
                      le:3.6354028320312500e+02 }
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
               splits:
                  - { var:5, quality:4.5479820251464844e+01,
                      le:1.4711874389648438e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:7.7305503845214844e+01,
                      le:1.0922291259765625e+03 }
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
                  - { var:6, quality:8.9832847595214844e+01,
                      le:5.4709167480468750e+02 }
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
                  - { var:3, quality:3.9369790649414062e+02,
                      le:5.0277328491210938e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.6239739990234375e+02,
                      le:4.3579064941406250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.8212609863281250e+02,
                      le:3.6433184814453125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6049209594726562e+02,
                      le:5.3282922363281250e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5477774620056152e+01,
                      le:3.7252319335937500e+02 }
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
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.3269092559814453e+01,
                      le:4.9384356689453125e+02 }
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
                  - { var:6, quality:3.7666384887695312e+02,
                      le:6.2911425781250000e+02 }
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
                  - { var:6, quality:1.7286109924316406e+02,
                      le:5.3148632812500000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.2704833984375000e+01,
                      le:4.1588751220703125e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.2041534423828125e+01,
                      le:4.6188970947265625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:1.5774958801269531e+02,
                      le:1.1881897449493408e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:5.4322998046875000e+01,
                      le:4.5875231933593750e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.9725616455078125e+01,
                      le:3.9792648315429688e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.6675682067871094e+01,
                      le:6.1842034912109375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.2417217254638672e+01,
                      le:4.2613211059570312e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.3220660400390625e+02,
                      le:2.4576409912109375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2879457092285156e+02,
                      le:4.5686239624023438e+02 }
            -
               depth: 8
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
                  - { var:8, quality:1.2505413818359375e+03,
                      le:5.7236560058593750e+02 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3333409423828125e+03,
                      le:1.2274629211425781e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0467785644531250e+03,
                      le:1.4497163295745850e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.6785156250000000e+02,
                      le:3.6883139038085938e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.4043099975585938e+02,
                      le:3.4121337890625000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.6835060119628906e+02,
                      le:4.0857080078125000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.3056195068359375e+02,
                      le:4.0351065063476562e+02 }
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
                  - { var:8, quality:8.6048545837402344e+01,
                      le:3.7670190429687500e+02 }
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
                  - { var:5, quality:1.0833643798828125e+03,
                      le:2.2216250610351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.0740045166015625e+02,
                      le:5.2376727294921875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.6813055419921875e+02,
                      le:4.9501367187500000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.3662170410156250e+02,
                      le:4.8899884033203125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.3282299804687500e+02,
                      le:1.2686741352081299e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.2501713562011719e+02,
                      le:7.6976782226562500e+02 }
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
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.1137920379638672e+01,
                      le:1.3486900634765625e+03 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.1109252929687500e+02,
                      le:4.8743615722656250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8942759704589844e+02,
                      le:3.3840142822265625e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4979627990722656e+02,
                      le:2.9067333984375000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.8448959350585938e+01,
                      le:4.2108416748046875e+02 }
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
               splits:
                  - { var:6, quality:1.4886230468750000e+02,
                      le:4.6286483764648438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.3958833312988281e+02,
                      le:9.7117537260055542e-01 }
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
               depth: 7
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
                  - { var:5, quality:5.5146783447265625e+02,
                      le:1.4567498779296875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4892161560058594e+02,
                      le:1.2800985717773438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5279321289062500e+02,
                      le:4.3684930419921875e+02 }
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
               splits:
                  - { var:5, quality:3.9772988891601562e+02,
                      le:2.7698748779296875e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.8128213500976562e+02,
                      le:1.6775000000000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.2031585693359375e+01,
                      le:1.6304376220703125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.3459728240966797e+01,
                      le:3.9365478515625000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.1081584930419922e+01,
                      le:5.4962695312500000e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.3703697204589844e+01,
                      le:2.6327949762344360e-01 }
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
               depth: 8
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
                  - { var:3, quality:3.5487274169921875e+02,
                      le:3.6565244197845459e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.4199435424804688e+02,
                      le:6.4520776367187500e+02 }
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
                  - { var:2, quality:1.2921719360351562e+02,
                      le:1.9907308959960938e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.6058860778808594e+01,
                      le:3.8006091308593750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1222745895385742e+01,
                      le:3.9956771850585938e+02 }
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
                  - { var:1, quality:6.2228279113769531e+01,
                      le:1.2237404785156250e+03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.7766662597656250e+01,
                      le:4.7178778076171875e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.6602819824218750e+02,
                      le:5.4794409179687500e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.2603579101562500e+03,
                      le:1.6070486450195312e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.2278560791015625e+03,
                      le:4.4631079101562500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.3747186279296875e+02,
                      le:2.5789227294921875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1482263183593750e+02,
                      le:3.3175457763671875e+02 }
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
               splits:
                  - { var:1, quality:7.4928002929687500e+02,
                      le:1.3341733398437500e+03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.1578503417968750e+02,
                      le:2.1906875610351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.8556121826171875e+02,
                      le:8.2033985853195190e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6.1207940673828125e+02,
                      le:6.6039208984375000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.6364746093750000e+02,
                      le:6.2234938144683838e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.5394061279296875e+02,
                      le:1.5583526611328125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.0331268310546875e+02,
                      le:9.9043746948242188e+01 }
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
                  - { var:7, quality:2.7405871582031250e+02,
                      le:3.9056600952148438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7339688110351562e+02,
                      le:4.8111340332031250e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.3470912170410156e+02,
                      le:4.1152938842773438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.0688008117675781e+02,
                      le:1.3395638465881348e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.9763546752929688e+02,
                      le:7.1493743896484375e+01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.5818931579589844e+01,
                      le:4.7236767578125000e+02 }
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
                  - { var:5, quality:5.2264217376708984e+01,
                      le:1.5939999389648438e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.0257572174072266e+01,
                      le:3.4864236450195312e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2207627105712891e+02,
                      le:3.7048205566406250e+02 }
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
                  - { var:9, quality:3.0794552612304688e+02,
                      le:2.3718435668945312e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8406779479980469e+02,
                      le:3.8483593750000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7533374023437500e+02,
                      le:3.6313940429687500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.2543170928955078e+01,
                      le:4.2373724365234375e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.9267834472656250e+02,
                      le:1.0789610290527344e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.5940148925781250e+02,
                      le:4.3625704956054688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.3276342391967773e+01,
                      le:5.0054113769531250e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.1886315917968750e+02,
                      le:4.3582833862304688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.0572782897949219e+02,
                      le:3.4604507446289062e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.0732978820800781e+01,
                      le:1.1833882331848145e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.9014987945556641e+01,
                      le:1.0567157268524170e+00 }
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
                  - { var:4, quality:1.8309863281250000e+02,
                      le:1.4186310768127441e+00 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0106534576416016e+02,
                      le:4.7860626220703125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.7069019317626953e+01,
                      le:2.3010000610351562e+02 }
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
                  - { var:8, quality:1.0893615722656250e+02,
                      le:5.5843829345703125e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:9.1798858642578125e+01,
                      le:1.0518300781250000e+03 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2721420288085938e+02,
                      le:5.2793835449218750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.3580824279785156e+02,
                      le:1.0751538085937500e+03 }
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
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.1321716308593750e+02,
                      le:4.6716656494140625e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.5439282226562500e+02,
                      le:3.1546112060546875e+02 }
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
                  - { var:7, quality:1.3854531860351562e+02,
                      le:5.4770520019531250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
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
                  - { var:6, quality:1.2308251953125000e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.7520056152343750e+02,
                      le:2.1681134033203125e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.2561886596679688e+02,
                      le:1.2460028076171875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.1600506591796875e+02,
                      le:2.1973750305175781e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.0084918212890625e+02,
                      le:3.8226843261718750e+02 }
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
                  - { var:8, quality:1.1791956787109375e+03,
                      le:5.7497967529296875e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0857010498046875e+03,
                      le:4.7647467041015625e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.2578973388671875e+02,
                      le:1.3260864257812500e+03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.3647161865234375e+02,
                      le:4.2152178955078125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.8590570068359375e+02,
                      le:2.3590938746929169e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.9014987945556641e+01,
                      le:3.9336431884765625e+02 }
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
               splits:
                  - { var:6, quality:7.8786499023437500e+02,
                      le:4.2449951171875000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.6502012634277344e+02,
                      le:8.8144922256469727e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.4717416381835938e+02,
                      le:7.2993993759155273e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.1723789215087891e+01,
                      le:5.0680731201171875e+02 }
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
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.6477136230468750e+02,
                      le:4.9130096435546875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.9723023986816406e+02,
                      le:3.4433880615234375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.8599449157714844e+01,
                      le:3.4799414062500000e+02 }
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
                  - { var:0, quality:1.2724288940429688e+02,
                      le:5.6715539550781250e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1617022705078125e+02,
                      le:3.9180343627929688e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.2405815124511719e+01,
                      le:4.4881738281250000e+02 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.7116928100585938e+01,
                      le:4.6776577758789062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.5846271514892578e+01,
                      le:5.0306866455078125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1154695892333984e+02,
                      le:4.7488211059570312e+02 }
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
                  - { var:7, quality:5.0869720458984375e+02,
                      le:4.4371667480468750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.6285516357421875e+02,
                      le:4.5832952880859375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:4.5068139648437500e+02,
                      le:6.7900329589843750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.9901690673828125e+02,
                      le:3.2784326171875000e+02 }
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
                  - { var:3, quality:7.5363403320312500e+01,
                      le:5.8980906009674072e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.4364639282226562e+01,
                      le:8.1275622558593750e+02 }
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
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.5870642089843750e+02,
                      le:6.2593457031250000e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3141153564453125e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2813516845703125e+03,
                      le:3.9513540649414062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.1037170410156250e+02,
                      le:3.7643041992187500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3412426757812500e+02,
                      le:1.7891488647460938e+02 }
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
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1496088867187500e+03,
                      le:5.7745202636718750e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0896833496093750e+03,
                      le:4.8482611083984375e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.6927941894531250e+02,
                      le:1.5527576208114624e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.7772717285156250e+02,
                      le:4.6677554321289062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.0001367187500000e+02,
                      le:1.2419421386718750e+03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.3850457763671875e+02,
                      le:2.6011248779296875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.0229297637939453e+01,
                      le:5.2885371446609497e-01 }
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
                  - { var:0, quality:4.9370239257812500e+01,
                      le:8.0828912353515625e+02 }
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
                  - { var:9, quality:5.9523784637451172e+01,
                      le:3.3669400024414062e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.9622142791748047e+01,
                      le:7.5715982913970947e-01 }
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
                  - { var:6, quality:5.7786506652832031e+01,
                      le:6.3317395019531250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.2891284179687500e+02,
                      le:3.7249990844726562e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.6034111022949219e+01,
                      le:3.7219357490539551e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.6782974243164062e+01,
                      le:4.0226730346679688e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.4850955963134766e+01,
                      le:1.6252675056457520e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4954708099365234e+01,
                      le:5.4457122802734375e+02 }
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
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.0692343139648438e+02,
                      le:3.6245922851562500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.6270043945312500e+02,
                      le:3.0553125000000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.3881881713867188e+02,
                      le:3.5046981811523438e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.1649539184570312e+02,
                      le:1.4104374694824219e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.1451596069335938e+02,
                      le:4.5299822998046875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.7687580108642578e+01,
                      le:6.8107714843750000e+02 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.1494891357421875e+02,
                      le:4.9960955810546875e+02 }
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
                  - { var:5, quality:1.4769770507812500e+03,
                      le:1.6151875305175781e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.5482244873046875e+02,
                      le:4.5923840332031250e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.7988934326171875e+02,
                      le:1.3952192687988281e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.0551696777343750e+02,
                      le:1.2324914932250977e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.7594583129882812e+02,
                      le:2.5681251525878906e+01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.5447766113281250e+02,
                      le:3.6849169921875000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.8096371459960938e+02,
                      le:9.4730854034423828e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.0771090698242188e+02,
                      le:4.0444610595703125e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.2407727050781250e+02,
                      le:3.1187310791015625e+02 }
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
                  - { var:1, quality:4.4406817626953125e+02,
                      le:3.5639868164062500e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6139930725097656e+02,
                      le:4.3821759033203125e+02 }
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
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.0256735229492188e+02,
                      le:5.7990930175781250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.2450552368164062e+02,
                      le:6.7006248474121094e+01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.8608410644531250e+02,
                      le:2.8434381103515625e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.5962272644042969e+01,
                      le:5.7749587297439575e-01 }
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
                  - { var:6, quality:6.9993026733398438e+01,
                      le:3.8574511718750000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.5701927185058594e+01,
                      le:4.1205319213867188e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.1820693969726562e+01,
                      le:1.6852231025695801e+00 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.0944915771484375e+01,
                      le:4.8235076904296875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.7044692993164062e+01,
                      le:2.9044784545898438e+02 }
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
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.8684942626953125e+02,
                      le:6.1495019531250000e+02 }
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
                  - { var:7, quality:8.4473364257812500e+02,
                      le:4.4663534545898438e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.2926885986328125e+02,
                      le:3.7840646362304688e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.1101284790039062e+02,
                      le:3.9714105224609375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7281935119628906e+02,
                      le:1.0755968017578125e+03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.1379482269287109e+02,
                      le:4.1808560180664062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.9414133071899414e+01,
                      le:5.9155712890625000e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.4302046203613281e+02,
                      le:2.6717407226562500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.9793441772460938e+01,
                      le:3.9098248291015625e+02 }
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
                  - { var:3, quality:2.6224981689453125e+02,
                      le:7.2980660200119019e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.1411892700195312e+02,
                      le:2.4497500610351562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.1071273803710938e+01,
                      le:2.3624374389648438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.9708877563476562e+01,
                      le:3.5634402465820312e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.0099609375000000e+01,
                      le:4.5848248291015625e+02 }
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
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.0891860961914062e+01,
                      le:4.3555963134765625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.7663520812988281e+01,
                      le:6.7550146579742432e-01 }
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
                  - { var:6, quality:4.0343845367431641e+01,
                      le:4.9734246826171875e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.5446972656250000e+02,
                      le:5.2665173339843750e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.3712362670898438e+02,
                      le:3.1479376220703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.6396417236328125e+02,
                      le:5.3229077148437500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.2495111083984375e+02,
                      le:4.5525762939453125e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4876051025390625e+03,
                      le:2.1688749694824219e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1603669433593750e+03,
                      le:3.6868130493164062e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.8819299316406250e+02,
                      le:3.1398660278320312e+02 }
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
                  - { var:5, quality:1.1367791748046875e+03,
                      le:3.3506248474121094e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.7452474975585938e+02,
                      le:5.3738348388671875e+02 }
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
               splits:
                  - { var:8, quality:7.9997113037109375e+02,
                      le:4.8799996948242188e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.1889001464843750e+02,
                      le:1.5136874389648438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.4689678955078125e+02,
                      le:1.4471875000000000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.9333599853515625e+02,
                      le:5.3234301757812500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.1490747070312500e+02,
                      le:1.7561981201171875e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.5048065185546875e+01,
                      le:1.8964667320251465e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.0930335998535156e+01,
                      le:3.8292080688476562e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.9646200180053711e+01,
                      le:1.4646249389648438e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.7452328491210938e+02,
                      le:4.2107354736328125e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.3618962097167969e+02,
                      le:1.1382972412109375e+03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.0661640930175781e+02,
                      le:3.5580130004882812e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.8247932434082031e+01,
                      le:4.3761724853515625e+02 }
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
                  - { var:2, quality:7.8859484863281250e+02,
                      le:2.5818737792968750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.6129760742187500e+02,
                      le:2.8155752563476562e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.5913293457031250e+02,
                      le:4.9961614990234375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.6595867919921875e+02,
                      le:4.0101214599609375e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:3.0114999389648438e+02,
                      le:4.6014215087890625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.4832988739013672e+01,
                      le:2.3708123779296875e+02 }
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
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2181625366210938e+02,
                      le:1.3008835449218750e+03 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.5450897216796875e+02,
                      le:5.1886450195312500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.4152583312988281e+02,
                      le:6.4098236083984375e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.1618106842041016e+01,
                      le:2.4494999694824219e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.6437805175781250e+01,
                      le:3.8942309570312500e+02 }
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
                  - { var:8, quality:1.1206710052490234e+02,
                      le:3.0466613769531250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.1270391464233398e+01,
                      le:3.3022183227539062e+02 }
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
                  - { var:5, quality:1.0283843994140625e+02,
                      le:3.0491876220703125e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.1810062408447266e+01,
                      le:4.5610302734375000e+02 }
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
                  - { var:0, quality:1.0735714111328125e+03,
                      le:2.1478657531738281e+02 }
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.5162805175781250e+02,
                      le:1.1952848815917969e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:3.5513806152343750e+02,
                      le:4.5778775024414062e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0582899475097656e+02,
                      le:3.4869281005859375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.0585800170898438e+01,
                      le:5.5203808593750000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:3.1379776000976562e+02,
                      le:1.3131875610351562e+02 }
            -
               depth: 4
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
                  - { var:4, quality:9.0742572021484375e+02,
                      le:1.4772471189498901e+00 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.8532604980468750e+02,
                      le:2.2218124389648438e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.2248101806640625e+02,
                      le:3.6758709716796875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.9634860229492188e+02,
                      le:1.7228033447265625e+02 }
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
                  - { var:7, quality:7.8375244140625000e+02,
                      le:4.4786419677734375e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.3775506591796875e+02,
                      le:1.1648377685546875e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.3986462402343750e+02,
                      le:3.3804580688476562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3678517150878906e+02,
                      le:3.6551831054687500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.4960519409179688e+02,
                      le:4.9218121337890625e+02 }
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
                  - { var:8, quality:1.5663902282714844e+02,
                      le:5.2066381835937500e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.4344058227539062e+02,
                      le:5.9800756835937500e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.7863090515136719e+01,
                      le:6.3436340332031250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.5071823120117188e+02,
                      le:7.5135147571563721e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8368183898925781e+02,
                      le:3.8811968994140625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:4.7687580108642578e+01,
                      le:2.1742230224609375e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.3053778076171875e+02,
                      le:3.2921661376953125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.7421951293945312e+01,
                      le:4.2000964355468750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3066054344177246e+01,
                      le:2.8906314086914062e+02 }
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
                  - { var:8, quality:2.1191592407226562e+02,
                      le:4.9224188232421875e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.0712921142578125e+01,
                      le:4.5647473144531250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.9721664428710938e+01,
                      le:3.1856823730468750e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:8.2143333435058594e+01,
                      le:3.5419079589843750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:8.0758338928222656e+01,
                      le:2.0660793781280518e-01 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4641540527343750e+02,
                      le:4.1493347167968750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.2969165039062500e+02,
                      le:4.3594750976562500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.7660403442382812e+02,
                      le:1.2049705505371094e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.9762472534179688e+02,
                      le:5.1681872558593750e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.4458236694335938e+02,
                      le:3.7735357666015625e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.7582916259765625e+01,
                      le:1.8410000610351562e+02 }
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
               splits:
                  - { var:4, quality:1.8974034118652344e+02,
                      le:1.7033514976501465e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.3523620605468750e+01,
                      le:1.0227620849609375e+03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.3591163635253906e+01,
                      le:1.9312738037109375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.0437294006347656e+01,
                      le:3.9382888793945312e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.7389082336425781e+02,
                      le:2.9102499389648438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.7236457824707031e+02,
                      le:3.6244433593750000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.5904005050659180e+01,
                      le:4.3201718139648438e+02 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.8415509033203125e+02,
                      le:5.2074426269531250e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3154017333984375e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.2641712646484375e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.1660881347656250e+03,
                      le:2.3327651977539062e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.4517950439453125e+02,
                      le:1.1493525390625000e+03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.2095776367187500e+02,
                      le:1.1384999847412109e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.7641690063476562e+02,
                      le:5.3398248291015625e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.4881099700927734e+01,
                      le:3.6354028320312500e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.9063061523437500e+02,
                      le:5.5568933105468750e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.5543884277343750e+02,
                      le:2.1721875000000000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.4499682617187500e+02,
                      le:2.0138125610351562e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.2693180084228516e+01,
                      le:4.9895147705078125e+02 }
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
                  - { var:1, quality:5.1981744384765625e+02,
                      le:3.2362786865234375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.7722805786132812e+02,
                      le:9.0363997220993042e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:5.0836456298828125e+01,
                      le:9.2070353031158447e-01 }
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
                  - { var:2, quality:2.7871563720703125e+02,
                      le:2.0333985900878906e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.5529364013671875e+02,
                      le:2.7996875000000000e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.3885522460937500e+02,
                      le:3.5071136474609375e+02 }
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
               splits:
                  - { var:7, quality:2.2664082336425781e+02,
                      le:3.9436029052734375e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.3210018157958984e+01,
                      le:3.4705810546875000e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.4362716674804688e+01,
                      le:3.8483593750000000e+02 }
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
                  - { var:0, quality:2.3908128356933594e+02,
                      le:9.1680285644531250e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.9479017639160156e+02,
                      le:3.1856823730468750e+02 }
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
                  - { var:6, quality:6.6804458618164062e+01,
                      le:3.6315417480468750e+02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.9748669433593750e+02,
                      le:4.3725881958007812e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.0693893432617188e+02,
                      le:5.3359271240234375e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.5785503387451172e+01,
                      le:3.4019131469726562e+02 }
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
                  - { var:5, quality:1.7606175231933594e+02,
                      le:1.4539375305175781e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.1532704162597656e+02,
                      le:3.1479376220703125e+02 }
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
                  - { var:9, quality:6.0624853515625000e+02,
                      le:4.9960955810546875e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.2728986816406250e+03,
                      le:1.2427930450439453e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.2109853515625000e+03,
                      le:4.3594750976562500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2139786376953125e+03,
                      le:2.4115458679199219e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.6549734497070312e+02,
                      le:1.1382972412109375e+03 }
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
                  - { var:6, quality:1.2213123779296875e+03,
                      le:5.2549047851562500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0973553466796875e+03,
                      le:3.7850469970703125e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.0814785766601562e+02,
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
                  - { var:8, quality:6.5655334472656250e+01,
                      le:3.3088912963867188e+02 }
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
                  - { var:7, quality:9.4883630371093750e+02,
                      le:5.1498913574218750e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:9.5058453369140625e+02,
                      le:1.3260864257812500e+03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.3286157226562500e+02,
                      le:5.7372558593750000e+02 }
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
                  - { var:2, quality:5.7044963836669922e+01,
                      le:4.3763372802734375e+02 }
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
                  - { var:4, quality:2.2795074462890625e+01,
                      le:1.2470891475677490e+00 }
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
                  - { var:8, quality:6.3776446533203125e+02,
                      le:4.7273049926757812e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:4.2977896118164062e+02,
                      le:3.9311502075195312e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.5335702514648438e+02,
                      le:6.3655918836593628e-01 }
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
               splits:
                  - { var:3, quality:3.8369293212890625e+02,
                      le:4.6054068207740784e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.1532704162597656e+02,
                      le:5.0811270141601562e+02 }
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
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.9423199462890625e+02,
                      le:4.6792257690429688e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.4123339843750000e+02,
                      le:6.1141888427734375e+02 }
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
                  - { var:0, quality:1.3171826171875000e+02,
                      le:6.4371447753906250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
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
                  - { var:9, quality:1.2748312988281250e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2665891113281250e+03,
                      le:4.0364343261718750e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.9306475830078125e+02,
                      le:2.1721875000000000e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.8629809570312500e+02,
                      le:2.3022517395019531e+02 }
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
                  - { var:8, quality:4.3688653564453125e+02,
                      le:4.1002996826171875e+02 }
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
                  - { var:8, quality:1.0950343017578125e+03,
                      le:5.7054388427734375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.2288446044921875e+02,
                      le:9.8532775878906250e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.7608026123046875e+02,
                      le:2.1702499389648438e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.3868157958984375e+02,
                      le:1.3501647949218750e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.5091430664062500e+02,
                      le:1.4790625000000000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.1822302246093750e+02,
                      le:3.6830462646484375e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.4275570678710938e+02,
                      le:3.4721896362304688e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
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
                  - { var:9, quality:3.4999816894531250e+02,
                      le:3.6254428100585938e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:8.1191703796386719e+01,
                      le:4.0966979980468750e+02 }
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
                  - { var:8, quality:3.1339553833007812e+02,
                      le:4.8828890991210938e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2938383483886719e+02,
                      le:4.2137966918945312e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:7.1977439880371094e+01,
                      le:2.2484837341308594e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.7797206878662109e+01,
                      le:3.2802499389648438e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.4262477874755859e+01,
                      le:1.1767829589843750e+03 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.2017417907714844e+01,
                      le:3.8049798583984375e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.7615280151367188e+01,
                      le:4.3779046630859375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.8889034271240234e+01,
                      le:3.1506164550781250e+02 }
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
                  - { var:2, quality:2.0920381164550781e+02,
                      le:3.6749816894531250e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0355251312255859e+01,
                      le:4.3663098144531250e+02 }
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
                  - { var:8, quality:5.2860302734375000e+02,
                      le:6.3136572265625000e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2895507812500000e+03,
                      le:3.7254608154296875e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.4182684326171875e+02,
                      le:1.0017500305175781e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.7342926025390625e+02,
                      le:3.1431079101562500e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.0052755737304688e+02,
                      le:1.2460028076171875e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.9015289306640625e+02,
                      le:1.4735523986816406e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.7484674072265625e+02,
                      le:2.3018408203125000e+02 }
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
                  - { var:7, quality:1.1703475341796875e+03,
                      le:4.2322122192382812e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.4414385986328125e+02,
                      le:4.9501367187500000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.5129986572265625e+02,
                      le:4.0545922851562500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.7619812011718750e+02,
                      le:4.2394946289062500e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6321890258789062e+02,
                      le:3.0013827514648438e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.4230429077148438e+02,
                      le:2.6984863281250000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.0355251312255859e+01,
                      le:6.0833710432052612e-01 }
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
                  - { var:9, quality:5.5717437744140625e+02,
                      le:3.5251589965820312e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.8515792846679688e+02,
                      le:2.8316894173622131e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.1886333465576172e+01,
                      le:3.1142260742187500e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.5634044647216797e+01,
                      le:1.3296875000000000e+02 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.7668746948242188e+01,
                      le:1.4178750610351562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.9405382156372070e+01,
                      le:1.4646875000000000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.1076955795288086e+01,
                      le:3.9787567138671875e+02 }
            -
               depth: 9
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
                  - { var:9, quality:1.5537702941894531e+02,
                      le:3.6820330810546875e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.5502899169921875e+01,
                      le:3.0255627441406250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.1303283691406250e+01,
                      le:4.4964376831054688e+02 }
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
                  - { var:9, quality:8.2479162597656250e+02,
                      le:4.3582833862304688e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:5.8882165527343750e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4714196777343750e+02,
                      le:7.5135147571563721e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.1544163513183594e+02,
                      le:4.3673138427734375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.2795074462890625e+01,
                      le:2.9367681884765625e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:5.0836456298828125e+01,
                      le:7.6047343015670776e-01 }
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
                  - { var:5, quality:5.7756286621093750e+02,
                      le:1.4616250610351562e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.1623405456542969e+01,
                      le:2.6802593994140625e+02 }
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
                  - { var:8, quality:5.4730242919921875e+02,
                      le:4.3271597290039062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0325367736816406e+02,
                      le:4.0051379394531250e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.8449404907226562e+02,
                      le:5.7740588378906250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.2570023345947266e+02,
                      le:5.1358288574218750e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.3623092651367188e+01,
                      le:2.4102636718750000e+02 }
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
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.2967239990234375e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.3254172363281250e+03,
                      le:3.7185559082031250e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.9687243652343750e+02,
                      le:3.6185260009765625e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.7971151733398438e+02,
                      le:1.7891488647460938e+02 }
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
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1200596923828125e+03,
                      le:3.0025001525878906e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.1736965942382812e+02,
                      le:6.2627917480468750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1730524902343750e+03,
                      le:2.3080624389648438e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.1884039306640625e+02,
                      le:1.4326591491699219e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.7304998779296875e+02,
                      le:9.2896807193756104e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.3326055908203125e+02,
                      le:5.1349395751953125e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.9480304718017578e+01,
                      le:3.9362713623046875e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1591392517089844e+02,
                      le:4.1409036254882812e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.8842117309570312e+01,
                      le:2.0165773010253906e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.7176502227783203e+01,
                      le:3.0339111328125000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.2799293518066406e+01,
                      le:3.5355087280273438e+02 }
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
                  - { var:1, quality:7.7101715087890625e+01,
                      le:1.1382972412109375e+03 }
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
                  - { var:9, quality:7.8140243530273438e+01,
                      le:4.3743301391601562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.1113449096679688e+02,
                      le:2.3473437500000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:3.7897903442382812e+02,
                      le:5.1700389385223389e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.4925000000000000e+02,
                      le:5.2398144531250000e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4263531494140625e+02,
                      le:3.2940509033203125e+02 }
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
                  - { var:6, quality:1.8487944030761719e+02,
                      le:5.3462023925781250e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4336166381835938e+02,
                      le:3.9670669555664062e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.8649147033691406e+01,
                      le:2.4585624694824219e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.6518611907958984e+01,
                      le:2.6272613525390625e+02 }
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
               splits:
                  - { var:8, quality:1.0099551391601562e+02,
                      le:5.3476843261718750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2061967849731445e+01,
                      le:5.4988000488281250e+02 }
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
                  - { var:4, quality:1.1851715850830078e+02,
                      le:4.4470220804214478e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.9014987945556641e+01,
                      le:1.2090476074218750e+03 }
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
                  - { var:6, quality:1.0954029846191406e+02,
                      le:5.7275122070312500e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.3757480621337891e+01,
                      le:4.2546234130859375e+02 }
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
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.2555385742187500e+03,
                      le:1.2413080596923828e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2267899169921875e+03,
                      le:4.4766870117187500e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2990418701171875e+03,
                      le:3.9469012451171875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.8206823730468750e+02,
                      le:2.1927084350585938e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.2779394531250000e+02,
                      le:3.7643041992187500e+02 }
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
                  - { var:5, quality:7.9680096435546875e+02,
                      le:2.4339373779296875e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.0832421875000000e+02,
                      le:4.4936395263671875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.8955200195312500e+02,
                      le:1.6752448081970215e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.0236676025390625e+02,
                      le:4.7273049926757812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.9307910156250000e+02,
                      le:2.1208125305175781e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.3349899291992188e+01,
                      le:3.3616070556640625e+02 }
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
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.8724338531494141e+01,
                      le:2.3000903320312500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1995946884155273e+01,
                      le:1.4687500000000000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.1116632461547852e+01,
                      le:5.5274621582031250e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:4.2219932556152344e+01,
                      le:1.3262510299682617e+00 }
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
                  - { var:6, quality:7.5100715637207031e+01,
                      le:4.7384005737304688e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.9114059448242188e+01,
                      le:9.0649334716796875e+02 }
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
                  - { var:3, quality:6.2812780761718750e+02,
                      le:5.2069103717803955e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.3136718750000000e+02,
                      le:4.3594750976562500e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.2647630310058594e+02,
                      le:2.4170190429687500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.9448553466796875e+02,
                      le:3.3097159862518311e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.9622142791748047e+01,
                      le:3.4060159301757812e+02 }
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
               splits:
                  - { var:2, quality:4.2900592803955078e+01,
                      le:2.6226437377929688e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.8277395629882812e+02,
                      le:5.2028729248046875e+02 }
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
                  - { var:6, quality:3.0629971313476562e+02,
                      le:4.5929064941406250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.6437805175781250e+01,
                      le:4.5610302734375000e+02 }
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
                  - { var:5, quality:3.3569461059570312e+02,
                      le:1.5907501220703125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.3423320770263672e+01,
                      le:2.6941436767578125e+02 }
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
                  - { var:1, quality:3.1299276733398438e+02,
                      le:5.1009448242187500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2044189453125000e+02,
                      le:5.1983184814453125e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.2520109558105469e+02,
                      le:4.2915365600585938e+02 }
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
                  - { var:6, quality:1.2475715332031250e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.5295983886718750e+02,
                      le:3.0003399658203125e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.1243963623046875e+02,
                      le:2.1677255249023438e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.7287805175781250e+02,
                      le:2.1652841186523438e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0862438964843750e+03,
                      le:4.8881121826171875e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.5642169189453125e+02,
                      le:2.3165625000000000e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.1038745117187500e+02,
                      le:1.3296591796875000e+03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.2864508056640625e+02,
                      le:4.1384088134765625e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.4154229736328125e+02,
                      le:3.5249285888671875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.7261132812500000e+02,
                      le:5.3169335937500000e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.7957908630371094e+01,
                      le:1.3661874389648438e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.9752313613891602e+01,
                      le:8.3557318115234375e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6051565551757812e+02,
                      le:6.0221520996093750e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.0959640502929688e+01,
                      le:7.8381248474121094e+01 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.8844801330566406e+02,
                      le:2.8558905029296875e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1348412322998047e+02,
                      le:6.0189367675781250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.0202637481689453e+02,
                      le:5.9516992187500000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.5977210998535156e+01,
                      le:2.4339373779296875e+02 }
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
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.4293469238281250e+02,
                      le:1.1802824401855469e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.4230345153808594e+02,
                      le:4.6557354736328125e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.5223731994628906e+02,
                      le:5.7422668457031250e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:4.0220333099365234e+01,
                      le:6.2904144287109375e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.4584829711914062e+02,
                      le:5.7565582275390625e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.9219906616210938e+02,
                      le:5.3056251525878906e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.1203241729736328e+02,
                      le:6.0590136718750000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.4467781066894531e+01,
                      le:2.3656964302062988e+00 }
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
                  - { var:4, quality:8.3505577087402344e+01,
                      le:1.2269332408905029e+00 }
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
                  - { var:3, quality:1.3330636596679688e+02,
                      le:6.1539930105209351e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.1825685501098633e+01,
                      le:4.6982836914062500e+02 }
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
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2082478027343750e+03,
                      le:5.7372558593750000e+02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3240767822265625e+03,
                      le:1.2368083190917969e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2650883789062500e+03,
                      le:3.6882098388671875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.6911895751953125e+02,
                      le:2.1791874694824219e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.0368946838378906e+02,
                      le:3.6412100219726562e+02 }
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
                  - { var:2, quality:8.7006799316406250e+02,
                      le:9.2686721801757812e+01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.7520458984375000e+02,
                      le:4.1461346435546875e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.5801629638671875e+02,
                      le:4.6128530883789062e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.3988238525390625e+02,
                      le:4.4455834960937500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.3265002441406250e+02,
                      le:2.7187066650390625e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.6472720336914062e+02,
                      le:3.2262426757812500e+02 }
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
                  - { var:9, quality:5.6511975097656250e+02,
                      le:3.4447698974609375e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.5346551513671875e+02,
                      le:1.5782651901245117e+00 }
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
                  - { var:1, quality:3.1825685501098633e+01,
                      le:1.1234293212890625e+03 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.4033711242675781e+02,
                      le:1.4529317617416382e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.6379504394531250e+02,
                      le:7.6663267612457275e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.4333557128906250e+02,
                      le:3.1903991699218750e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.0210191345214844e+02,
                      le:3.3079754638671875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0128344726562500e+02,
                      le:5.3924792480468750e+02 }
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
               splits:
                  - { var:7, quality:9.3661369323730469e+01,
                      le:4.7312322998046875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.5325592041015625e+01,
                      le:5.4827258300781250e+02 }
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
                  - { var:6, quality:3.1940231323242188e+01,
                      le:6.2210070800781250e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:6.9837577819824219e+01,
                      le:1.2885443115234375e+03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5108947753906250e+01,
                      le:5.0399737548828125e+02 }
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
               splits:
                  - { var:7, quality:5.7944179534912109e+01,
                      le:4.9291174316406250e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:2.9622142791748047e+01,
                      le:4.7644934082031250e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.9592706298828125e+02,
                      le:2.7608749389648438e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.5692066955566406e+02,
                      le:6.5476995849609375e+02 }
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
                  - { var:6, quality:8.6781654357910156e+01,
                      le:5.9382238769531250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.5920117187500000e+02,
                      le:5.9142114257812500e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.2827714843750000e+03,
                      le:1.2157599639892578e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3196044921875000e+03,
                      le:2.2144999694824219e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2032924804687500e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.7245898437500000e+02,
                      le:2.0364616394042969e+02 }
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
                  - { var:9, quality:1.1436303710937500e+03,
                      le:4.2420196533203125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.3741015625000000e+02,
                      le:4.0090626478195190e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.6215405273437500e+02,
                      le:4.0329168701171875e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.2712425231933594e+02,
                      le:2.3280592346191406e+02 }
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
                  - { var:4, quality:7.2511480712890625e+02,
                      le:1.6762095689773560e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.1601574707031250e+02,
                      le:1.5996365547180176e+00 }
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
                  - { var:8, quality:2.2050542831420898e+01,
                      le:2.3000903320312500e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.0072025299072266e+01,
                      le:3.7174810791015625e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.2799293518066406e+01,
                      le:1.8197605609893799e+00 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.0016149902343750e+02,
                      le:6.1148352050781250e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.1410028076171875e+02,
                      le:4.3588296508789062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:5.0831970214843750e+01,
                      le:3.9888940429687500e+02 }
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
                  - { var:7, quality:4.8028726196289062e+02,
                      le:4.8191326904296875e+02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.4126106262207031e+01,
                      le:4.8220657348632812e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:6.9640222167968750e+02,
                      le:3.2064477539062500e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:3.8626354980468750e+02,
                      le:3.3418273925781250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:3.0438958740234375e+02,
                      le:4.4655426025390625e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:8.4971794128417969e+01,
                      le:4.0479864501953125e+02 }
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
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0025817108154297e+02,
                      le:3.4205200195312500e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.4982994079589844e+01,
                      le:3.9591445922851562e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.5225000000000000e+02,
                      le:5.1526507568359375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.9479849243164062e+02,
                      le:1.3070610351562500e+03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4846205139160156e+02,
                      le:3.8558706665039062e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.0671963500976562e+02,
                      le:2.5663516235351562e+02 }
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
               splits:
                  - { var:9, quality:2.2128431701660156e+02,
                      le:4.1060150146484375e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.0526989746093750e+02,
                      le:3.7332971191406250e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.9014987945556641e+01,
                      le:4.0483911132812500e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.4081837463378906e+02,
                      le:5.8980906009674072e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.4006927490234375e+02,
                      le:3.3103747558593750e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:2.6575162887573242e+01,
                      le:3.4375817871093750e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.4267691040039062e+02,
                      le:3.3951318359375000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.7415140151977539e+01,
                      le:3.9485638427734375e+02 }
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
                  - { var:7, quality:1.2806136474609375e+03,
                      le:1.7565258789062500e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.5807546997070312e+02,
                      le:1.4298016357421875e+02 }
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
                  - { var:5, quality:1.3759263916015625e+03,
                      le:2.1791874694824219e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2937559814453125e+03,
                      le:3.9641653442382812e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.9348406982421875e+02,
                      le:3.7601165771484375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.4997093200683594e+01,
                      le:2.9239752197265625e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1306955566406250e+03,
                      le:4.5899169921875000e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.5796795654296875e+02,
                      le:1.1476884765625000e+03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:9.0547930908203125e+02,
                      le:1.7336490154266357e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.6871301269531250e+02,
                      le:4.6567332744598389e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8.6471087646484375e+02,
                      le:5.2370654296875000e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8.6258300781250000e+02,
                      le:3.4759652709960938e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.0466540527343750e+02,
                      le:3.4793334960937500e+02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:8.3553710937500000e+01,
                      le:7.7422436523437500e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:7.1317657470703125e+01,
                      le:3.8813702392578125e+02 }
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
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.3008715820312500e+02,
                      le:6.1456616210937500e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.4787951660156250e+02,
                      le:5.2398144531250000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.2471771240234375e+02,
                      le:3.9179681396484375e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.9252621459960938e+02,
                      le:2.5152685546875000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.9582852172851562e+02,
                      le:6.1271771240234375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.0860511779785156e+01,
                      le:4.0513287353515625e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4581608581542969e+02,
                      le:9.1850305175781250e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.2667712402343750e+02,
                      le:4.3271597290039062e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:5.1129696655273438e+02,
                      le:3.2510375976562500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.4739808349609375e+03,
                      le:2.1906875610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.0853929443359375e+03,
                      le:1.4434317016601562e+02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.2489898681640625e+02,
                      le:2.8139007091522217e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.6597131347656250e+02,
                      le:4.2350988769531250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.7706295776367188e+02,
                      le:2.0600622558593750e+02 }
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
                  - { var:5, quality:3.8950430297851562e+02,
                      le:3.6362499237060547e+01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.9731451416015625e+02,
                      le:4.7674761962890625e+02 }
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
                  - { var:6, quality:1.6150508117675781e+02,
                      le:6.0132629394531250e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.2306888580322266e+01,
                      le:3.6401553344726562e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8.5931604003906250e+02,
                      le:3.9194506835937500e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.0345956420898438e+02,
                      le:2.1131007385253906e+02 }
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
               splits:
                  - { var:8, quality:7.9019293212890625e+02,
                      le:5.7095556640625000e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.9178387451171875e+02,
                      le:4.6481286621093750e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.0138909912109375e+02,
                      le:1.6852231025695801e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.8817327880859375e+02,
                      le:1.5782651901245117e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.8446325683593750e+02,
                      le:7.2539234161376953e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.5325592041015625e+01,
                      le:7.2203528881072998e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:3.1326807022094727e+01,
                      le:2.3214700317382812e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1222745895385742e+01,
                      le:5.4255541992187500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.5276027679443359e+01,
                      le:1.6783749389648438e+02 }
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
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.9081823730468750e+02,
                      le:5.2549047851562500e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.1415521240234375e+02,
                      le:4.2137966918945312e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.7278466796875000e+02,
                      le:2.2773001098632812e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.0165692138671875e+02,
                      le:4.2217587280273438e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:9.3739524841308594e+01,
                      le:2.8893280029296875e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5441653442382812e+02,
                      le:4.5113085937500000e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.1076953887939453e+01,
                      le:4.3753353881835938e+02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.2353381347656250e+02,
                      le:2.7949374389648438e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.5435391235351562e+02,
                      le:3.9142199707031250e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.8155927658081055e+01,
                      le:1.9337821006774902e-01 }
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
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3088087158203125e+03,
                      le:1.2319626617431641e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2446380615234375e+03,
                      le:4.1167364501953125e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.0896154785156250e+02,
                      le:7.6790815591812134e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:8.5105444335937500e+02,
                      le:2.2042062377929688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.8844065856933594e+02,
                      le:3.5859069824218750e+02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.2530639648437500e+02,
                      le:2.4537399291992188e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.8092727661132812e+02,
                      le:2.2834375000000000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.2095203399658203e+02,
                      le:3.0040270996093750e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.6025225830078125e+02,
                      le:2.1341613769531250e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.6122457885742188e+02,
                      le:4.8970080566406250e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.3730243682861328e+01,
                      le:1.3912687301635742e+00 }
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
                  - { var:8, quality:2.7258801269531250e+02,
                      le:5.8031225585937500e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.4311608886718750e+02,
                      le:3.3256248474121094e+01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.5681277465820312e+02,
                      le:4.8730596923828125e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.3938299560546875e+02,
                      le:1.6818737792968750e+02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.6365800476074219e+02,
                      le:6.3171716308593750e+02 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.3303497314453125e+02,
                      le:4.7767901611328125e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.6453753662109375e+02,
                      le:1.2364733886718750e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.2581317138671875e+02,
                      le:4.2322122192382812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.7034991455078125e+02,
                      le:1.6057212352752686e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.6195251464843750e+02,
                      le:9.1445922851562500e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.6111132812500000e+02,
                      le:8.9516186714172363e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.0868946075439453e+01,
                      le:5.3933399915695190e-01 }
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
                  - { var:6, quality:1.1844480895996094e+02,
                      le:5.9235693359375000e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.0687690734863281e+01,
                      le:3.3475372314453125e+02 }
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
               splits:
                  - { var:1, quality:9.6540237426757812e+01,
                      le:5.0954244995117188e+02 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.3345680236816406e+01,
                      le:2.7665063476562500e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:5.9977394104003906e+01,
                      le:4.5496206665039062e+02 }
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
                  - { var:6, quality:2.5402890014648438e+02,
                      le:5.3443090820312500e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.6231288909912109e+01,
                      le:6.0307019948959351e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.9986488342285156e+01,
                      le:5.1193099975585938e+02 }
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
                  - { var:3, quality:2.4748051452636719e+02,
                      le:2.1743038296699524e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:2.4805876159667969e+02,
                      le:6.9680291748046875e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3.6343097686767578e+01,
                      le:5.3906463623046875e+02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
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
                  - { var:9, quality:1.2730205078125000e+03,
                      le:1.2274629211425781e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.2432459716796875e+03,
                      le:4.4774661254882812e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.5678173828125000e+02,
                      le:1.3260864257812500e+03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:8.8797436523437500e+02,
                      le:2.6100851440429688e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.6361242675781250e+02,
                      le:1.5374649763107300e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.7126123046875000e+02,
                      le:8.0998671054840088e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.2517864990234375e+02,
                      le:1.2120357900857925e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.2592871093750000e+02,
                      le:1.0227135620117188e+03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.5535070800781250e+02,
                      le:2.7177856445312500e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4259869384765625e+02,
                      le:2.2790441894531250e+02 }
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
                  - { var:3, quality:4.6418695068359375e+02,
                      le:2.8629571199417114e-01 }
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
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.4668821716308594e+02,
                      le:2.6266360473632812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.1568610382080078e+02,
                      le:2.3866465759277344e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.1451538085937500e+01,
                      le:5.8321081542968750e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.6185905456542969e+01,
                      le:3.0385626220703125e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.6289944458007812e+02,
                      le:1.2703125000000000e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.1805888366699219e+02,
                      le:1.9622457885742188e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:5.0530548095703125e+01,
                      le:1.1944097900390625e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:4.5531684875488281e+01,
                      le:5.6758666992187500e+02 }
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
                  - { var:4, quality:8.4906318664550781e+01,
                      le:1.9175126552581787e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.0819435119628906e+01,
                      le:3.3704785156250000e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.4269725799560547e+01,
                      le:3.6899755859375000e+02 }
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
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.6443595886230469e+01,
                      le:3.2105364990234375e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1202907562255859e+01,
                      le:3.7682894897460938e+02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:9.5574725341796875e+02,
                      le:1.5753750610351562e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.1514965820312500e+02,
                      le:6.1148352050781250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.8729135131835938e+02,
                      le:6.3173291015625000e+02 }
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
                  - { var:6, quality:6.4400250244140625e+02,
                      le:5.1385491943359375e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:8.4971839904785156e+01,
                      le:4.5649600219726562e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:2.2795074462890625e+01,
                      le:6.6711282730102539e-01 }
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
                  - { var:5, quality:5.7624005126953125e+02,
                      le:3.0113125610351562e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.7526968383789062e+02,
                      le:3.9272113037109375e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.4009387969970703e+01,
                      le:2.2584672546386719e+02 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3738900756835938e+02,
                      le:4.1619375610351562e+02 }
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
                  - { var:5, quality:1.4612928466796875e+03,
                      le:1.4791250610351562e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0189271850585938e+03,
                      le:1.7218927001953125e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.4992706298828125e+02,
                      le:3.3632009887695312e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.0151458740234375e+01,
                      le:1.4631099700927734e+00 }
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
                  - { var:5, quality:8.3712792968750000e+02,
                      le:8.3106246948242188e+01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.7428674316406250e+02,
                      le:4.2888069152832031e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.1193939208984375e+02,
                      le:2.1418444824218750e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.0855117797851562e+02,
                      le:2.1018749237060547e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2482714843750000e+02,
                      le:3.5270678710937500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.0880444335937500e+02,
                      le:4.7686688232421875e+02 }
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
               splits:
                  - { var:9, quality:2.3547399902343750e+02,
                      le:3.8201538085937500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.0133464813232422e+01,
                      le:4.2974998474121094e+01 }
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
                  - { var:2, quality:2.4163598632812500e+02,
                      le:3.2821484375000000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.1479702758789062e+02,
                      le:5.2674999237060547e+01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8350392150878906e+02,
                      le:4.8818661499023438e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.7746231079101562e+01,
                      le:1.8257337951660156e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.4281282043457031e+02,
                      le:6.6773641109466553e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.3055354309082031e+02,
                      le:3.6383639526367188e+02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.4699249267578125e+01,
                      le:3.1675805664062500e+02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.1085975646972656e+01,
                      le:4.6312402343750000e+02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1690583229064941e+01,
                      le:7.9425003051757812e+01 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6.4820327758789062e+01,
                      le:3.7162704467773438e+02 }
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
                  - { var:6, quality:2.2786618041992188e+02,
                      le:5.4165399169921875e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.5574264526367188e+01,
                      le:2.5682876586914062e+02 }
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
                  - { var:6, quality:1.9306416320800781e+02,
                      le:5.5159167480468750e+02 }
            -
               depth: 5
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
                  - { var:9, quality:8.6911932373046875e+02,
                      le:3.4146423339843750e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.9675253295898438e+02,
                      le:4.2776385498046875e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.8143347167968750e+02,
                      le:2.3529641723632812e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1082946777343750e+02,
                      le:3.4566220092773438e+02 }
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
                  - { var:0, quality:2.4697801208496094e+02,
                      le:4.6594018554687500e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.8745597839355469e+02,
                      le:9.4202354550361633e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.9136648559570312e+02,
                      le:2.3252612304687500e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:1.9567530822753906e+02,
                      le:3.9072515869140625e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.9074577331542969e+01,
                      le:2.3702148437500000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.4738677978515625e+01,
                      le:1.2767273187637329e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.9516029357910156e+01,
                      le:6.1458264160156250e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.6670111083984375e+02,
                      le:4.1844012451171875e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.7950794219970703e+01,
                      le:4.7624444580078125e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:4.0894500732421875e+01,
                      le:5.7072753906250000e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.4881099700927734e+01,
                      le:5.4637591552734375e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.6110717773437500e+02,
                      le:4.8137033081054688e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:1.4737760925292969e+02,
                      le:4.0272741699218750e+02 }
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
                  - { var:1, quality:5.8680627441406250e+02,
                      le:8.6779089355468750e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:1.2373487854003906e+02,
                      le:4.3873724365234375e+02 }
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
                  - { var:5, quality:1.4082576904296875e+03,
                      le:2.0695623779296875e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1240029296875000e+03,
                      le:3.7247778320312500e+02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0098942260742188e+03,
                      le:2.1681134033203125e+02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.3342611694335938e+02,
                      le:3.3195068359375000e+02 }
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
                  - { var:7, quality:1.0052949829101562e+03,
                      le:4.5615490722656250e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.3427966308593750e+02,
                      le:4.2980004882812500e+02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.0288854980468750e+02,
                      le:3.9513540649414062e+02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.0747805023193359e+02,
                      le:2.6563626098632812e+02 }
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
                  - { var:0, quality:6.6175604248046875e+02,
                      le:1.0058444824218750e+03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.8322851562500000e+02,
                      le:1.5782651901245117e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.7162414550781250e+02,
                      le:5.1605047607421875e+02 }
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
                  - { var:5, quality:2.3085128784179688e+01,
                      le:1.5016874694824219e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:8.6645378112792969e+01,
                      le:2.0834872436523438e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.3410095214843750e+02,
                      le:3.3761468505859375e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.0148086547851562e+02,
                      le:4.8191326904296875e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.9723773193359375e+02,
                      le:6.3131793212890625e+02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.5353668212890625e+01,
                      le:6.3736315917968750e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.9034191894531250e+02,
                      le:3.8358544921875000e+02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:2.3996250915527344e+02,
                      le:6.1271771240234375e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.9924249267578125e+02,
                      le:2.2141250610351562e+02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.2380508422851562e+01,
                      le:1.0898266601562500e+03 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:6.8451458740234375e+02,
                      le:3.3349334716796875e+02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.9981494140625000e+02,
                      le:3.0782812500000000e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.9285009765625000e+02,
                      le:7.7684110403060913e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.4123935699462891e+01,
                      le:4.1516650390625000e+02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:6.2947033691406250e+02,
                      le:4.7767901611328125e+02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.6313427734375000e+02,
                      le:2.3107499694824219e+02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9014987945556641e+01,
                      le:3.7013565063476562e+02 }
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
                  - { var:9, quality:5.5639050292968750e+02,
                      le:3.6916699218750000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.5087272644042969e+02,
                      le:6.9372747802734375e+02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:4.5747402191162109e+01,
                      le:4.9033654785156250e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.4123935699462891e+01,
                      le:6.6586852073669434e-01 }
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
                  - { var:9, quality:1.2755231933593750e+03,
                      le:1.2413080596923828e+02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:1.3160791015625000e+03,
                      le:2.1906875610351562e+02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.0920052490234375e+03,
                      le:4.3390911865234375e+02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.6641821289062500e+02,
                      le:1.2948381347656250e+03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.5281372070312500e+02,
                      le:1.4330581426620483e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.9885778808593750e+02,
                      le:4.7638134765625000e+02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.7225091552734375e+02,
                      le:2.8700000762939453e+01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:7.0693969726562500e+02,
                      le:2.4058560180664062e+02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.3825451660156250e+02,
                      le:3.2371856689453125e+02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.6049984741210938e+02,
                      le:2.1208125305175781e+02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8074331665039062e+02,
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.0393493652343750e+02,
                      le:3.5071917724609375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.7660705566406250e+02,
                      le:4.0533337402343750e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0485552215576172e+02,
                      le:1.6056973266601562e+02 }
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
                  - { var:7, quality:6.7543014526367188e+01,
                      le:4.1409036254882812e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.0762832641601562e+01,
                      le:3.8538897705078125e+02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.8740487670898438e+02,
                      le:5.9785510253906250e+02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.5969845581054688e+02,
                      le:4.7721844482421875e+02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.6411691284179688e+02,
                      le:4.5328646850585938e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:7.5602117919921875e+02,
                      le:3.6801904296875000e+02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:4.9964373779296875e+02,
                      le:5.6958117675781250e+02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:5.0592013549804688e+02,
                      le:2.2144999694824219e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:3.4033443450927734e+01,
                      le:1.8770172595977783e+00 }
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
                  - { var:1, quality:4.9123867797851562e+02,
                      le:3.3239282226562500e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:1.4315603637695312e+02,
                      le:3.3553198242187500e+02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:1.3420840454101562e+02,
                      le:1.4108218383789062e+02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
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
                  - { var:3, quality:3.4843560791015625e+02,
                      le:7.0112061500549316e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1517930603027344e+02,
                      le:3.8483593750000000e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:4.8743495941162109e+01,
                      le:3.1112481689453125e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:3.3215625762939453e+01,
                      le:2.5396258544921875e+02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.3115225219726562e+02,
                      le:5.5487982177734375e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1706867980957031e+02,
                      le:4.0133612060546875e+02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:8, quality:2.0228202819824219e+02,
                      le:4.6983963012695312e+02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:1.1124247741699219e+02,
                      le:4.4435498046875000e+02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:7.6805793762207031e+01,
                      le:2.4025625610351562e+02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:6, quality:7.8144729614257812e+01,
                      le:4.2746640014648438e+02 }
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
               splits:
                  - { var:9, quality:1.4641540527343750e+02,
                      le:2.9497250366210938e+02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
