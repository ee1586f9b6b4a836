&orma#:,1
º{l