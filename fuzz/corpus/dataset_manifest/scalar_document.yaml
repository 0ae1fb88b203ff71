descr[training, ting
