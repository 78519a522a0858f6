biofsi_validation_case(ctc_cell LIBS biofsi_ctc QUICK_TIMEOUT 150)
