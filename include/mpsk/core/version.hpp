#pragma once
#define MPSK_VERSION "0.1.0"
