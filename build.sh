gcc -O2 -I/work/hperf/include -o /tmp/hp/$1 /tmp/hp/$1.c /work/hperf/build/libwheelrail.a $(pkg-config --libs gsl fftw3 libfyaml) -lm
